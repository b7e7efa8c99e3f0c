// sightline plot FILE... -o OUT.svg|OUT.png: curves, control polygons, convex
// hulls, knots and, on request, blending functions.
#include "apps/plot.h"

#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "apps/commands.h"
#include "apps/help.h"
#include "visibility/figure_file.h"

namespace sightline::apps {

visibility::PlotCurve to_plot_curve(const scene::CurveEntry& entry) {
  visibility::PlotCurve plot =
      std::visit([&](const auto& c) { return visibility::plot_curve(c, entry.name); }, entry.curve);
  if (!entry.data_points.empty()) {
    plot.points.clear();
    for (const auto& p : entry.data_points) plot.points.push_back({p.x, p.y});
    plot.interpolates = true;
    plot.knot_points.clear();
  }
  return plot;
}

namespace {

struct PlotCommand {
  std::vector<std::string> files;
  std::string output;
  visibility::PlotOptions options;
  bool no_hull = false, no_control = false, no_knots = false;
  double scale = 2.0;
  std::string title;
};

}  // namespace

void register_plot(CLI::App& app) {
  auto command = std::make_shared<PlotCommand>();
  auto* plot = app.add_subcommand(
      "plot", "Plot curves with control polygons, convex hulls, knots and blending functions");
  plot->add_option("FILE", command->files, "Curve files (JSON)")->required();
  set_examples(plot, {"sightline plot out/knot_kinds.json -o knots.svg",
                      "sightline plot out/periodic_basis.json --basis --levels -o basis.png",
                      "sightline plot out/bezier.json out/nurbs_circle.json -o both.svg"});
  plot->add_option("-o,--output", command->output, "Output OUT.svg or OUT.png")->required();
  plot->add_flag("--basis", command->options.basis,
                 "Add a panel of each curve's blending functions");
  plot->add_flag("--levels", command->options.levels,
                 "With --basis: every level B_{k,1}..B_{k,d} of the Cox-de Boor recursion");
  plot->add_flag("--no-hull", command->no_hull,
                 "Do not draw the convex hull of the control points");
  plot->add_flag("--no-control", command->no_control, "Do not draw the control polygon");
  plot->add_flag("--no-knots", command->no_knots, "Do not mark the knots on the curve");
  plot->add_option("--title", command->title, "Title of the curve panel (default: the file names)");
  plot->add_option("--scale", command->scale, "PNG pixels per figure pixel")
      ->check(CLI::Range(0.25, 8.0));
  plot->callback([command] {
    visibility::check_figure_path(command->output);
    std::vector<visibility::PlotCurve> curves;
    std::string names;
    for (const auto& file : command->files) {
      for (const auto& entry : scene::read_curve_file(file)) curves.push_back(to_plot_curve(entry));
      names += (names.empty() ? "" : ", ") + std::filesystem::path(file).filename().string();
    }
    auto options = command->options;
    options.title = command->title.empty() ? names : command->title;
    options.convex_hull = !command->no_hull;
    options.control_polygon = !command->no_control;
    options.knots = !command->no_knots;
    visibility::write_figure(visibility::plot_curves(curves, options), command->output,
                             command->scale);
  });
}

}  // namespace sightline::apps
