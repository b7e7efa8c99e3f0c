// sightline hlr INPUT -o OUT.svg: a hidden-line drawing of a mesh, a surface
// file, a Bezier patch file or the teapot, by Appel's or Roberts' algorithm,
// as plotter-ready SVG (or PNG); a summary on stderr.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "apps/camera_options.h"
#include "apps/commands.h"
#include "apps/curve_file.h"
#include "apps/mesh_input.h"
#include "curves/input_error.h"
#include "curves/sampling.h"
#include "meshing/input_file.h"
#include "visibility/appel.h"
#include "visibility/figure_file.h"
#include "visibility/line_drawing_file.h"
#include "visibility/roberts.h"

namespace sightline::apps {

namespace {

using curves::InputError;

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
  CameraOptions camera;
};

// A curve of a curve file as a 3D polyline within 1e-4 of its control
// points' extent (2D curves in the plane z = 0).
std::vector<glm::dvec3> sample_curve(const CurveEntry& entry) {
  std::vector<glm::dvec3> out;
  std::visit(
      [&](const auto& curve) {
        glm::dvec3 lo(1e300), hi(-1e300);
        for (const auto& p : curve.points()) {
          glm::dvec3 q(0.0);
          for (int k = 0; k < static_cast<int>(p.length()); ++k) q[k] = p[k];
          lo = glm::min(lo, q);
          hi = glm::max(hi, q);
        }
        const double tolerance = std::max(1e-4 * glm::length(hi - lo), 1e-12);
        for (const auto& s : curves::sample_adaptive(curve, tolerance)) {
          glm::dvec3 p(0.0);
          for (int k = 0; k < static_cast<int>(s.point.length()); ++k) p[k] = s.point[k];
          out.push_back(p);
        }
      },
      entry.curve);
  return out;
}

std::string fixed(double value, int digits = 1) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return buffer;
}

void run(const HlrCommand& c) {
  const auto start = std::chrono::steady_clock::now();
  visibility::check_figure_path(c.output);
  if (c.teapot && !c.input.empty()) throw InputError("give either INPUT or --teapot, not both");
  visibility::LineOutputOptions output;
  output.halo = c.halo;
  output.chain.min_length = c.min_length;
  output.svg.stroke_width = c.stroke;
  output.svg.margin_mm = c.margin;
  if (!c.page.empty()) {
    output.svg.page_mm = visibility::page_size_mm(c.page);
    if (!output.svg.page_mm)
      throw InputError(
          "--page " + c.page +
          ": expected a4, a3, a5, letter, legal or WxH in millimetres such as 300x200");
    if (!(c.margin >= 0.0 &&
          2.0 * c.margin < std::min(output.svg.page_mm->x, output.svg.page_mm->y)))
      throw InputError("--margin " + curves::format_number(c.margin) +
                       ": the margins must leave room on the page");
  }

  // A curve file is drawn as its curves; anything else as a mesh. A .json
  // file is read once and parsed as what it holds.
  std::vector<visibility::WorldSegment> curves;
  glm::dvec3 lo(1e300), hi(-1e300);
  // (Built in place: an OpenMesh polyhedron has a virtual destructor and so no
  // move assignment; assigning would copy the whole mesh.)
  const meshing::Polyhedron mesh = [&]() -> meshing::Polyhedron {
    if (c.teapot || meshing::lower_extension(c.input) != ".json")
      return load_mesh(c.input, c.teapot, grid_options(c.grid));
    const std::string text = meshing::read_input_file(c.input, "curve or surface");
    if (!looks_like_curve_file(text))
      return tessellate_surfaces(parse_surface_file(text, c.input), grid_options(c.grid));
    for (const auto& entry : parse_curve_file(text, c.input)) {
      const auto points = sample_curve(entry);
      for (const auto& p : points) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
      }
      visibility::append_polyline_segments(points, visibility::EdgeKind::curve, curves);
    }
    return {};
  }();
  const auto loaded = std::chrono::steady_clock::now();
  const visibility::View view =
      curves.empty() ? make_view(c.camera, mesh) : make_view(c.camera, lo, hi);
  visibility::HlrOptions options;
  options.edges.all_edges = c.edges == "all";
  options.edges.crease_angle = c.crease;
  options.keep_hidden = c.hidden == "dashed";
  const visibility::LineDrawing drawing =
      !curves.empty() ? visibility::draw_appel(visibility::project_scene(mesh, view), curves,
                                               options.keep_hidden)
      : c.algorithm == "roberts" ? visibility::draw_roberts(mesh, view, options)
                                 : visibility::draw_appel(mesh, view, options);
  const auto drawn = std::chrono::steady_clock::now();
  const auto report = visibility::write_line_drawing(drawing, c.output, output);
  const auto end = std::chrono::steady_clock::now();
  auto ms = [](auto from, auto to) {
    return std::chrono::duration<double, std::milli>(to - from).count();
  };
  std::cerr << "sightline hlr: algorithm=" << c.algorithm << " faces=" << mesh.n_faces()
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
      "Hidden-line drawing (SVG for plotters, or PNG) of a mesh file (.obj .off .ply .stl), a "
      "surface or curve file (.json), Bezier patches (.bpt) or --teapot");
  cmd->add_option("INPUT", c->input, "Mesh, surface, curve or Bezier patch file");
  cmd->add_option("-o,--output", c->output, "Output drawing: .svg or .png")->required();
  cmd->add_flag("--teapot", c->teapot, "Draw the built-in Utah teapot (the default)");
  cmd->add_option("--grid", c->grid, "UxV cells per patch when tessellating (default 8x8)");
  cmd->add_option("--algorithm", c->algorithm, "appel (any mesh) or roberts (convex solids)")
      ->check(CLI::IsMember({"appel", "roberts"}))
      ->capture_default_str();
  cmd->add_option("--edges", c->edges,
                  "feature (silhouettes, creases, boundaries) or all (wireframe)")
      ->check(CLI::IsMember({"feature", "all"}))
      ->capture_default_str();
  cmd->add_option("--crease", c->crease, "Crease angle between face normals, degrees")
      ->check(CLI::Range(0.0, 180.0))
      ->capture_default_str();
  cmd->add_option("--hidden", c->hidden, "none, or dashed to draw hidden lines dashed")
      ->check(CLI::IsMember({"none", "dashed"}))
      ->capture_default_str();
  cmd->add_option("--halo", c->halo,
                  "Haloed lines: gap in pixels where a line passes behind another")
      ->check(CLI::Range(0.0, 1000.0));
  cmd->add_option("--stroke", c->stroke, "Stroke width: pixels, or millimetres with --page")
      ->check(CLI::Range(0.0, 1000.0))
      ->capture_default_str();
  cmd->add_option("--min-length", c->min_length, "Drop pieces shorter than this, pixels")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  cmd->add_option("--page", c->page, "Fit on a page: a4, a3, a5, letter, legal or WxH (mm)");
  cmd->add_option("--margin", c->margin, "Page margin in millimetres")->capture_default_str();
  add_camera_options(*cmd, c->camera);
  cmd->callback([c] { run(*c); });
}

}  // namespace sightline::apps
