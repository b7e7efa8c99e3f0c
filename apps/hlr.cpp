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
#include "apps/mesh_input.h"
#include "curves/input_error.h"
#include "meshing/atomic_write.h"
#include "visibility/appel.h"
#include "visibility/chain_polylines.h"
#include "visibility/figure_file.h"
#include "visibility/haloed_lines.h"
#include "visibility/hidden_line_svg.h"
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

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

std::string fixed(double value, int digits = 1) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return buffer;
}

void run(const HlrCommand& c) {
  const auto start = std::chrono::steady_clock::now();
  const std::string ext = lower_extension(c.output);
  if (ext != ".svg" && ext != ".png")
    throw InputError(c.output + ": the output must be an .svg or .png file");
  if (c.teapot && !c.input.empty()) throw InputError("give either INPUT or --teapot, not both");
  std::optional<glm::dvec2> page;
  if (!c.page.empty()) {
    page = visibility::page_size_mm(c.page);
    if (!page)
      throw InputError("--page " + c.page +
                       ": expected a4, a3, a5, letter, legal or WxH in millimetres such as 300x200");
  }
  if (page && !(c.margin >= 0.0 && 2.0 * c.margin < std::min(page->x, page->y)))
    throw InputError("--margin " + curves::format_number(c.margin) +
                     ": the margins must leave room on the page");

  const meshing::Polyhedron mesh = load_mesh(c.input, c.teapot, grid_options(c.grid));
  const auto loaded = std::chrono::steady_clock::now();
  const visibility::View view = make_view(c.camera, mesh);
  visibility::HlrOptions options;
  options.edges.all_edges = c.edges == "all";
  options.edges.crease_angle = c.crease;
  options.keep_hidden = c.hidden == "dashed";
  const visibility::LineDrawing drawing = c.algorithm == "roberts"
                                              ? visibility::draw_roberts(mesh, view, options)
                                              : visibility::draw_appel(mesh, view, options);
  const auto drawn = std::chrono::steady_clock::now();
  const std::vector<visibility::LinePiece> haloed =
      c.halo > 0.0 ? visibility::haloed_lines(drawing.visible, c.halo)
                   : std::vector<visibility::LinePiece>{};
  const auto& visible_pieces = c.halo > 0.0 ? haloed : drawing.visible;
  visibility::ChainOptions chain;
  chain.min_length = c.min_length;
  visibility::ChainReport visible_report, hidden_report;
  const auto visible = visibility::chain_polylines(visible_pieces, chain, &visible_report);
  const auto hidden = visibility::chain_polylines(drawing.hidden, chain, &hidden_report);

  if (ext == ".svg") {
    visibility::HiddenLineSvgOptions svg;
    svg.stroke_width = c.stroke;
    svg.page_mm = page;
    svg.margin_mm = c.margin;
    meshing::atomic_write_text(
        c.output, visibility::hidden_line_svg(drawing.width, drawing.height, visible, hidden, svg));
  } else {
    visibility::write_figure(
        visibility::hidden_line_figure(drawing.width, drawing.height, visible, hidden, c.stroke),
        c.output);
  }
  const auto end = std::chrono::steady_clock::now();
  auto ms = [](auto from, auto to) {
    return std::chrono::duration<double, std::milli>(to - from).count();
  };
  std::cerr << "sightline hlr: algorithm=" << c.algorithm << " faces=" << mesh.n_faces()
            << " occluders=" << drawing.stats.occluders << " culled=" << drawing.stats.culled_faces
            << " edges=" << drawing.stats.edges_considered
            << " visible_px=" << fixed(drawing.stats.visible_length)
            << " hidden_px=" << fixed(drawing.stats.hidden_length)
            << " polylines=" << visible_report.polylines
            << " pen_travel_px=" << fixed(visible_report.travel_before) << "->"
            << fixed(visible_report.travel_after)
            << " load_ms=" << fixed(ms(start, loaded)) << " hlr_ms=" << fixed(ms(loaded, drawn))
            << " (visibility_ms=" << fixed(drawing.stats.milliseconds) << ")"
            << " output_ms=" << fixed(ms(drawn, end)) << " total_ms=" << fixed(ms(start, end)) << "\n";
}

}  // namespace

void register_hlr(CLI::App& app) {
  auto c = std::make_shared<HlrCommand>();
  auto* cmd = app.add_subcommand(
      "hlr",
      "Hidden-line drawing (SVG for plotters, or PNG) of a mesh file (.obj .off .ply .stl), a "
      "surface file (.json), Bezier patches (.bpt) or --teapot");
  cmd->add_option("INPUT", c->input, "Mesh, surface or Bezier patch file");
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
  cmd->add_option("--halo", c->halo, "Haloed lines: gap in pixels where a line passes behind another")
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
