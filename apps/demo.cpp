// sightline demo [--out DIR]: the gallery. Writes each built-in example curve
// file and its plots (SVG and PNG) into DIR, through the same reader and
// plotter as `sightline plot`.
#include <filesystem>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "apps/commands.h"
#include "apps/curve_file.h"
#include "apps/plot.h"
#include "curves/input_error.h"
#include "curves/sampling.h"
#include "meshing/atomic_write.h"
#include "meshing/bezier_patch_file.h"
#include "meshing/mesh_file.h"
#include "meshing/teapot.h"
#include "meshing/tessellate_surface.h"
#include "visibility/figure_file.h"

namespace sightline::apps {

namespace {

struct Example {
  const char* name;
  const char* title;
  bool basis;
  bool levels;
  const char* json;
};

const Example kExamples[] = {
    {"bezier", "A cubic Bezier curve and its Bernstein blending functions", true, false, R"json({
  "type": "bezier", "name": "cubic Bezier",
  "points": [[0, 0], [1, 2.2], [3, 2.6], [4, 0.4]]
})json"},
    {"knot_kinds", "One control polygon, three knot vectors (order 4)", false, false, R"json([
  {"type": "bspline", "name": "open (clamped)", "order": 4, "knots": "open",
   "points": [[0, 0], [1, 2], [2.5, 2.4], [3.5, 0.2], [5, 0.4], [6, 2.4], [7, 1.6]]},
  {"type": "bspline", "name": "periodic (uniform)", "order": 4, "knots": "periodic",
   "points": [[0, 0], [1, 2], [2.5, 2.4], [3.5, 0.2], [5, 0.4], [6, 2.4], [7, 1.6]]},
  {"type": "bspline", "name": "non-uniform", "order": 4,
   "knots": [0, 0, 0, 0, 0.5, 0.6, 2.5, 4, 4, 4, 4],
   "points": [[0, 0], [1, 2], [2.5, 2.4], [3.5, 0.2], [5, 0.4], [6, 2.4], [7, 1.6]]}
])json"},
    {"periodic_basis", "Order 3, periodic knots {0, ..., 6}: every level of Cox-de Boor", true,
     true,
     R"json({
  "type": "bspline", "name": "periodic quadratic", "order": 3, "knots": "periodic",
  "points": [[0, 0], [1, 2], [3, 2], [4, 0]]
})json"},
    {"open_basis", "Order 4 (cubic), open knots: the curve ends at its end points", true, false,
     R"json({
  "type": "bspline", "name": "open cubic", "degree": 3, "knots": "open",
  "points": [[0, 0], [0.5, 1.8], [2, 2.4], [3, 0.6], [4.5, 0.2], [5.5, 1.8], [7, 2]]
})json"},
    {"nurbs_circle", "A rational quadratic B-spline (NURBS) that is an exact circle", false, false,
     R"json({
  "type": "bspline", "name": "NURBS circle", "order": 3,
  "knots": [0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4],
  "points": [[1, 0], [1, 1], [0, 1], [-1, 1], [-1, 0], [-1, -1], [0, -1], [1, -1], [1, 0]],
  "weights": [1, 0.70710678118654752, 1, 0.70710678118654752, 1, 0.70710678118654752, 1,
              0.70710678118654752, 1]
})json"},
    {"interpolation", "Interpolation (through the points) vs approximation (near them)", false,
     false, R"json([
  {"type": "catmull-rom", "name": "Catmull-Rom",
   "points": [[0, 0], [1, 1.6], [2.2, 1.9], [3, 0.4], [4.2, 0.1], [5, 1.5], [6.2, 2]]},
  {"type": "interpolating", "name": "C2 cubic interpolation",
   "points": [[0, 0], [1, 1.6], [2.2, 1.9], [3, 0.4], [4.2, 0.1], [5, 1.5], [6.2, 2]]},
  {"type": "bspline", "name": "cubic B-spline", "order": 4, "knots": "open",
   "points": [[0, 0], [1, 1.6], [2.2, 1.9], [3, 0.4], [4.2, 0.1], [5, 1.5], [6.2, 2]]}
])json"},
};

// The teapot's patches as iso-parameter lines seen from the front (x, z),
// one colour per part: the surfaces before any hidden-line removal.
visibility::Figure teapot_figure() {
  const auto patches = meshing::teapot();
  const struct {
    const char* name;
    int first, last;
  } parts[] = {{"rim", 0, 3},     {"body", 4, 11}, {"handle", 12, 15},
               {"spout", 16, 19}, {"lid", 20, 27}, {"bottom", 28, 31}};
  std::vector<visibility::PlotCurve> curves;
  for (const auto& part : parts) {
    visibility::PlotCurve plot;
    plot.name = part.name;
    for (int p = part.first; p <= part.last; ++p) {
      for (int k = 0; k <= 4; ++k) {
        for (const auto& iso : {patches[p].iso_u(k / 4.0), patches[p].iso_v(k / 4.0)}) {
          std::vector<glm::dvec2> line;
          for (const auto& s : curves::sample_adaptive(iso, 2e-3))
            line.push_back({s.point.x, s.point.z});
          plot.extra_polylines.push_back(std::move(line));
        }
      }
    }
    curves.push_back(std::move(plot));
  }
  visibility::PlotOptions options;
  options.title =
      "The Utah teapot: 32 bicubic patches, iso-parameter lines (front view, all lines)";
  options.convex_hull = options.control_polygon = options.knots = false;
  options.y_label = "z";
  return visibility::plot_curves(curves, options);
}

}  // namespace

void register_demo(CLI::App& app) {
  auto out = std::make_shared<std::string>("out");
  auto* demo = app.add_subcommand(
      "demo", "Write the gallery (curve files and their plots, SVG and PNG) into a directory");
  demo->add_option("--out", *out, "Output directory (created if missing)")->capture_default_str();
  demo->callback([out] {
    const std::filesystem::path dir(*out);
    std::error_code error;
    std::filesystem::create_directories(dir, error);
    if (error || !std::filesystem::is_directory(dir)) {
      throw curves::InputError(dir.string() + ": cannot create the output directory" +
                               (error ? ": " + error.message() : std::string()));
    }
    for (const auto& example : kExamples) {
      const std::string file = std::string(example.name) + ".json";
      std::vector<visibility::PlotCurve> curves;
      for (const auto& entry : parse_curve_file(example.json, file)) {
        curves.push_back(to_plot_curve(entry));
      }
      visibility::PlotOptions options;
      options.title = example.title;
      options.basis = example.basis;
      options.levels = example.levels;
      const auto figure = visibility::plot_curves(curves, options);
      meshing::atomic_write_text(dir / file, std::string(example.json) + "\n");
      visibility::write_figure(figure, dir / (std::string(example.name) + ".svg"));
      visibility::write_figure(figure, dir / (std::string(example.name) + ".png"), 1.5);
    }
    // The teapot: its patches, its figure, and its tessellation.
    const auto patches = meshing::teapot();
    meshing::atomic_write_text(dir / "teapot.bpt", meshing::format_bezier_patches(patches));
    const auto figure = teapot_figure();
    visibility::write_figure(figure, dir / "teapot.svg");
    visibility::write_figure(figure, dir / "teapot.png", 1.5);
    meshing::TessellationOptions options;
    options.tolerance = 0.005;
    meshing::write_mesh(meshing::tessellate(patches, options), dir / "teapot.obj");
  });
}

}  // namespace sightline::apps
