// sightline plot FILE... -o OUT.svg|OUT.png: curves, control polygons, convex
// hulls, knots and, on request, blending functions.
#include "apps/plot.h"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "apps/commands.h"
#include "apps/help.h"
#include "core/input_file.h"
#include "meshing/bezier_patch_file.h"
#include "scene/surface_file.h"
#include "visibility/figure_file.h"

namespace sightline::apps {

visibility::PlotCurve to_plot_curve(const scene::CurveEntry& entry, visibility::PlotAxes axes) {
  visibility::PlotCurve plot = std::visit(
      [&](const auto& c) { return visibility::plot_curve(c, entry.name, axes); }, entry.curve);
  if (!entry.data_points.empty()) {
    plot.points.clear();
    for (const auto& p : entry.data_points) plot.points.push_back({p.x, p.y});
    plot.interpolates = true;
    plot.knot_points.clear();
  }
  return plot;
}

namespace {

// What the plot shows of one input file: a curve file's curves, or the
// iso-parameter lines of a surface file's (or Bezier patch file's) surfaces
// as one entry named after the file.
std::vector<visibility::PlotCurve> plot_file(const std::string& file, visibility::PlotAxes axes,
                                             int iso_lines) {
  std::vector<scene::AnySurface> surfaces;
  if (core::lower_extension(file) == ".bpt") {
    for (auto& patch : meshing::read_bezier_patches(file)) surfaces.emplace_back(std::move(patch));
  } else {
    const std::string text = core::read_input_file(file, "curve or surface");
    if (scene::looks_like_curve_file(text)) {
      std::vector<visibility::PlotCurve> curves;
      for (const auto& entry : scene::parse_curve_file(text, file))
        curves.push_back(to_plot_curve(entry, axes));
      return curves;
    }
    surfaces = scene::parse_surface_file(text, file);
  }
  visibility::PlotCurve plot;
  plot.name = std::filesystem::path(file).stem().string();
  for (const auto& surface : surfaces)
    std::visit([&](const auto& s) { visibility::add_iso_lines(plot, s, axes, iso_lines); },
               surface);
  return {plot};
}

struct PlotCommand {
  std::vector<std::string> files;
  std::string output;
  visibility::PlotOptions options;
  bool no_hull = false, no_control = false, no_knots = false;
  double scale = 2.0;
  std::string title;
  std::string axes = "xy";
  int iso_lines = 4;
};

}  // namespace

void register_plot(CLI::App& app) {
  auto command = std::make_shared<PlotCommand>();
  auto* plot = app.add_subcommand(
      "plot",
      "Plot curves with control polygons, convex hulls, knots, joints and blending functions, "
      "and surfaces as iso-parameter lines");
  plot->add_option("FILE", command->files,
                   "Curve files (JSON); surface files (JSON) and Bezier patch files (.bpt) are "
                   "drawn as iso-parameter lines")
      ->required();
  set_examples(plot, {"sightline plot out/knot_kinds.json -o knots.svg",
                      "sightline plot out/periodic_basis.json --basis --levels -o basis.png",
                      "sightline plot out/continuity.json --joints --no-hull -o joints.svg"});
  plot->add_option("-o,--output", command->output, "Output OUT.svg or OUT.png")->required();
  plot->add_flag("--basis", command->options.basis,
                 "Add a panel of each curve's blending functions");
  plot->add_flag("--levels", command->options.levels,
                 "With --basis: every level B_{k,1}..B_{k,d} of the Cox-de Boor recursion");
  plot->add_flag("--joints", command->options.joints,
                 "Mark each joint's continuity (C0, C1, C2; G1, G2 where higher): at the knots "
                 "inside each B-spline and where a curve starts at the end of the one before");
  plot->add_flag("--no-hull", command->no_hull,
                 "Do not draw the convex hull of the control points");
  plot->add_flag("--no-control", command->no_control, "Do not draw the control polygon");
  plot->add_flag("--no-knots", command->no_knots, "Do not mark the knots on the curve");
  plot->add_option("--axes", command->axes,
                   "The coordinates plotted: xy (from the top), xz (the front) or yz (the side)")
      ->check(CLI::IsMember({"xy", "xz", "yz"}))
      ->capture_default_str();
  plot->add_option("--iso-lines", command->iso_lines,
                   "Surfaces: iso-parameter lines at N+1 even steps in each direction")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  plot->add_option("--title", command->title, "Title of the curve panel (default: the file names)");
  plot->add_option("--scale", command->scale, "PNG pixels per figure pixel")
      ->check(CLI::Range(0.25, 8.0));
  plot->callback([command] {
    visibility::check_figure_path(command->output);
    const auto axes = command->axes == "xz"   ? visibility::PlotAxes::xz
                      : command->axes == "yz" ? visibility::PlotAxes::yz
                                              : visibility::PlotAxes::xy;
    std::vector<visibility::PlotCurve> curves;
    std::string names;
    for (const auto& file : command->files) {
      for (auto& shown : plot_file(file, axes, command->iso_lines))
        curves.push_back(std::move(shown));
      names += (names.empty() ? "" : ", ") + std::filesystem::path(file).filename().string();
    }
    auto options = command->options;
    options.title = command->title.empty() ? names : command->title;
    options.convex_hull = !command->no_hull;
    options.control_polygon = !command->no_control;
    options.knots = !command->no_knots;
    options.x_label = command->axes.substr(0, 1);
    options.y_label = command->axes.substr(1, 1);
    visibility::write_figure(visibility::plot_curves(curves, options), command->output,
                             command->scale);
  });
}

}  // namespace sightline::apps
