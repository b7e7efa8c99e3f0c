// sightline hlr INPUT -o OUT.svg: a hidden-line drawing of a scene file, a
// mesh, a surface or curve file, a Bezier patch file or the teapot, by a
// visible-line algorithm, as plotter-ready SVG (or PNG); a summary on stderr.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "apps/camera_options.h"
#include "apps/commands.h"
#include "apps/help.h"
#include "apps/option_values.h"
#include "core/input_error.h"
#include "scene/compose.h"
#include "scene/input_scene.h"
#include "visibility/figure_file.h"
#include "visibility/line_drawing_file.h"
#include "visibility/visible_line_algorithms.h"

namespace sightline::apps {

namespace {

using core::InputError;

struct HlrCommand {
  std::string input;
  std::string output;
  bool teapot = false;
  std::string grid;
  std::string algorithm = "appel";
  std::string edges = "feature";
  double crease = 30.0;
  std::string hidden = "none";
  double halo = 0.0;
  double stroke = 1.0;
  double min_length = 0.05;
  std::string page;
  double margin = 10.0;
  double contours = 0.0;  // interval; 0: none (or the scene file's)
  std::string iso;        // UxV iso-parameter cells per patch; empty: the scene file's
  double tol_px = 0.0;    // tessellation tolerance in pixels; 0: the scene file's
  bool intersections = false;
  bool hatch = false;
  CameraOptions camera;
  // The drawing options given on the command line (they override the scene file's).
  std::vector<CLI::Option*> given;
};

std::string fixed(double value, int digits = 1) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return buffer;
}

// The scene file's drawing options with the command line's over them.
scene::DrawingOptions drawing_options(const HlrCommand& c, scene::DrawingOptions d) {
  for (const CLI::Option* o : c.given) {
    if (o->count() == 0) continue;
    const std::string name = o->get_name();
    if (name == "--algorithm") d.algorithm = c.algorithm;
    if (name == "--edges") d.all_edges = c.edges == "all";
    if (name == "--crease") d.crease = c.crease;
    if (name == "--intersections") d.intersections = c.intersections;
    if (name == "--hatch" && c.hatch) d.hatch = visibility::HatchOptions{};
    if (name == "--hidden") d.hidden_dashed = c.hidden == "dashed";
    if (name == "--halo") d.halo = c.halo;
    if (name == "--stroke") d.stroke = c.stroke;
    if (name == "--min-length") d.min_length = c.min_length;
    if (name == "--page") d.page = c.page;
    if (name == "--margin") d.margin = c.margin;
  }
  return d;
}

visibility::LineOutputOptions output_options(const scene::DrawingOptions& d) {
  visibility::LineOutputOptions output;
  output.halo = d.halo.value_or(0.0);
  output.chain.min_length = d.min_length.value_or(0.05);
  output.svg.stroke_width = d.stroke.value_or(1.0);
  output.svg.margin_mm = d.margin.value_or(10.0);
  if (d.page) {
    output.svg.page_mm = visibility::page_size_mm(*d.page);
    if (!output.svg.page_mm)
      throw core::InputError(
          "--page " + *d.page +
          ": expected a4, a3, a5, letter, legal or WxH in millimetres such as 300x200");
    const double margin = output.svg.margin_mm;
    if (!(margin >= 0.0 && 2.0 * margin < std::min(output.svg.page_mm->x, output.svg.page_mm->y)))
      throw core::InputError("--margin " + core::format_number(margin) +
                             ": the margins must leave room on the page");
  }
  return output;
}

void run(const HlrCommand& c) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  visibility::check_figure_path(c.output);
  if (c.teapot && !c.input.empty())
    throw core::InputError("give either INPUT or --teapot, not both");
  auto [scene, source] = scene::input_scene(c.input);
  if (!c.grid.empty()) scene::set_tessellation(scene, grid_options(c.grid));
  if (c.tol_px > 0.0) scene::set_image_tolerance(scene, c.tol_px);
  if (c.contours > 0.0) scene::set_contours(scene, {c.contours, 0.0});
  if (!c.iso.empty()) {
    const auto [u, v] = parse_size(c.iso, "--iso", 1, meshing::kMaxIsoCells, "4x4");
    scene::set_iso_lines(scene, u, v);
  }
  const scene::DrawingOptions drawing_given = drawing_options(c, scene.drawing);
  const visibility::LineOutputOptions output = output_options(drawing_given);
  const std::string algorithm_name = drawing_given.algorithm.value_or("appel");
  const auto algorithm = visibility::find_visible_line_algorithm(algorithm_name);
  if (!algorithm) throw core::InputError("--algorithm " + algorithm_name + ": unknown algorithm");
  const auto [placed, view] = place_and_view(scene, source, c.camera);
  const scene::Composition composed = scene::compose(placed, &view);
  const auto loaded = clock::now();

  visibility::HlrOptions options;
  options.edges.all_edges = drawing_given.all_edges.value_or(false);
  options.edges.crease_angle = drawing_given.crease.value_or(30.0);
  options.edges.intersections = drawing_given.intersections.value_or(false);
  options.keep_hidden = drawing_given.hidden_dashed.value_or(false);
  if (drawing_given.hatch) {
    options.hatch = *drawing_given.hatch;
    options.hatch->shading.lights = scene.lights.lights;  // none: the default light
    if (scene.lights.ambient) options.hatch->shading.ambient = *scene.lights.ambient;
  }
  const visibility::LineDrawing drawing = algorithm->draw(composed.world, view, options);
  const auto drawn = clock::now();
  const auto report = visibility::write_line_drawing(drawing, c.output, output);
  const auto end = clock::now();
  auto ms = [](auto from, auto to) {
    return std::chrono::duration<double, std::milli>(to - from).count();
  };
  std::cerr << "sightline hlr: algorithm=" << algorithm->name << " objects=" << composed.objects
            << " objects_culled=" << composed.objects_culled
            << " faces=" << composed.world.mesh->n_faces()
            << " occluders=" << drawing.stats.occluders << " culled=" << drawing.stats.culled_faces
            << " edges=" << drawing.stats.edges_considered
            << " visible_px=" << fixed(drawing.stats.visible_length)
            << " hidden_px=" << fixed(drawing.stats.hidden_length)
            << " polylines=" << report.visible.polylines
            << " pen_travel_px=" << fixed(report.visible.travel_before) << "->"
            << fixed(report.visible.travel_after) << " load_ms=" << fixed(ms(start, loaded))
            << " hlr_ms=" << fixed(ms(loaded, drawn))
            << " (visibility_ms=" << fixed(drawing.stats.milliseconds) << ")"
            << " output_ms=" << fixed(ms(drawn, end)) << " total_ms=" << fixed(ms(start, end))
            << "\n";
}

}  // namespace

void register_hlr(CLI::App& app) {
  auto c = std::make_shared<HlrCommand>();
  auto* cmd = app.add_subcommand(
      "hlr",
      "Hidden-line drawing (SVG for plotters, or PNG) of a scene file (.json with \"objects\"), "
      "a mesh file (.obj .off .ply .stl), a surface or curve file (.json), Bezier patches "
      "(.bpt), an elevation image or --teapot. Options given here override the scene file's.");
  cmd->add_option("INPUT", c->input, "Scene, mesh, surface, curve or Bezier patch file");
  set_examples(cmd,
               {"sightline hlr --teapot --iso 4x4 --intersections --hidden dashed -o teapot.svg",
                "sightline hlr out/scenes/composed.json --page a4 -o scene.svg",
                "sightline hlr out/terrain.obj --contours 0.05 --edges feature -o map.svg"});
  cmd->add_option("-o,--output", c->output, "Output drawing: .svg or .png")->required();
  cmd->add_flag("--teapot", c->teapot, "Draw the built-in Utah teapot (the default)");
  cmd->add_option("--grid", c->grid,
                  "UxV cells per patch when tessellating (default 8x8; in a scene file, of "
                  "every teapot and surface object)");
  std::vector<std::string> names;
  std::string algorithm_help = "Visible-line algorithm:";
  for (const auto& a : visibility::visible_line_algorithms()) {
    names.emplace_back(a.name);
    algorithm_help += "\n  " + std::string(a.name) + ": " + std::string(a.summary);
  }
  auto& given = c->given;
  given.push_back(cmd->add_option("--algorithm", c->algorithm, algorithm_help)
                      ->check(CLI::IsMember(names))
                      ->capture_default_str());
  given.push_back(cmd->add_option("--edges", c->edges,
                                  "feature (silhouettes, creases, boundaries) or all (wireframe)")
                      ->check(CLI::IsMember({"feature", "all"}))
                      ->capture_default_str());
  given.push_back(
      cmd->add_option("--crease", c->crease, "Crease angle between face normals, degrees")
          ->check(CLI::Range(0.0, 180.0))
          ->capture_default_str());
  given.push_back(cmd->add_flag("--intersections", c->intersections,
                                "Also draw the lines where faces cross (of one object or two), "
                                "in the layer visible-intersection"));
  given.push_back(cmd->add_flag(
      "--hatch", c->hatch,
      "Tone drawn with lines for pen plotters: the shaded tone (the scene's lights, or one from "
      "over the left shoulder) hatched at 45 degrees below 0.7, crossed at -45 below 0.45 and "
      "at 90 below 0.2, 4 pixels apart, in layers hatch-1, hatch-2, hatch-3 (a scene file's "
      "drawing sets its own spacing, angles and levels)"));
  given.push_back(
      cmd->add_option("--hidden", c->hidden, "none, or dashed to draw hidden lines dashed")
          ->check(CLI::IsMember({"none", "dashed"}))
          ->capture_default_str());
  given.push_back(cmd->add_option("--halo", c->halo,
                                  "Haloed lines: gap in pixels where a line passes behind another")
                      ->check(CLI::Range(0.0, 1000.0)));
  given.push_back(
      cmd->add_option("--stroke", c->stroke, "Stroke width: pixels, or millimetres with --page")
          ->check(CLI::Range(0.0, 1000.0))
          ->capture_default_str());
  given.push_back(
      cmd->add_option("--min-length", c->min_length, "Drop pieces shorter than this, pixels")
          ->check(CLI::Range(0.0, 1e6))
          ->capture_default_str());
  given.push_back(
      cmd->add_option("--page", c->page, "Fit on a page: a4, a3, a5, letter, legal or WxH (mm)"));
  given.push_back(
      cmd->add_option("--margin", c->margin, "Page margin in millimetres")->capture_default_str());
  cmd->add_option("--contours", c->contours,
                  "Contour lines every H world units of height (z = 0, H, 2H, ...) on every "
                  "object, drawn in the layer visible-contour")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--tol-px", c->tol_px,
                  "Tessellate the teapot and surfaces to a chordal tolerance of T pixels in the "
                  "image, patch by patch by its distance from the eye, for silhouettes as smooth "
                  "as the drawing can show (--grid then only frames the default view)")
      ->check(CLI::Range(0.001, 100.0));
  cmd->add_option("--iso", c->iso,
                  "Iso-parameter lines of the teapot and surfaces: UxV cells per patch (per knot "
                  "span of a B-spline surface), on the tessellation's own grid lines, drawn in "
                  "the layer visible-iso");
  add_camera_options(*cmd, c->camera);
  cmd->callback([c] { run(*c); });
}

}  // namespace sightline::apps
