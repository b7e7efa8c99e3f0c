#include "visibility/curve_plot.h"

#include <algorithm>

#include <gtest/gtest.h>

namespace sightline::visibility {
namespace {

TEST(CurvePlot, CurvePolylineLiesInsideItsPanelAndKnotsAreMarked) {
  const curves::BSplineCurve2 curve({{0, 0}, {1, 2}, {3, 2}, {4, 0}, {5, 1}},
                                    curves::KnotVector::open(5, 3));
  const auto plot = plot_curve(curve, "test");
  EXPECT_EQ(plot.knot_points.size(), 4u);  // distinct knots 0, 1, 2, 3
  EXPECT_LT(glm::length(plot.polyline.front() - glm::dvec2(0, 0)), 1e-12);
  EXPECT_LT(glm::length(plot.polyline.back() - glm::dvec2(5, 1)), 1e-12);
  const std::vector<PlotCurve> curves{plot};
  PlotOptions options;
  options.basis = true;
  options.levels = true;
  const Figure figure = plot_curves(curves, options);
  int polylines = 0, hulls = 0;
  for (const auto& item : figure.items) {
    if (const auto* path = std::get_if<Path>(&item)) {
      for (const auto& p : path->points) {
        EXPECT_GE(p.x, 0.0);
        EXPECT_LE(p.x, figure.width);
        EXPECT_GE(p.y, 0.0);
        EXPECT_LE(p.y, figure.height);
      }
      if (path->closed && path->fill && path->fill_opacity < 1) ++hulls;
      ++polylines;
    }
  }
  EXPECT_GE(hulls, 1);
  // The curve panel plus one panel per level (3) with 7, 6 and 5 functions.
  EXPECT_GT(polylines, 7 + 6 + 5);
  EXPECT_GT(figure.height, 4 * 230.0);
}

TEST(CurvePlot, IsoLinesOfAPatchRunAlongItsBordersInTheChosenAxes) {
  std::vector<glm::dvec3> points;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) points.push_back({i, 0.5 * i * j, 10.0 + j});
  const curves::BezierPatch patch(3, 3, points);
  PlotCurve plot;
  add_iso_lines(plot, patch, PlotAxes::xz, 2);
  ASSERT_EQ(plot.extra_polylines.size(), 6u);  // u = 0, 1/2, 1 and v = 0, 1/2, 1
  for (const auto& iso : plot.extra_polylines) {
    ASSERT_GE(iso.size(), 2u);
    for (const auto& p : iso) {  // (x, z) of points on the patch
      EXPECT_GE(p.x, -1e-12);
      EXPECT_LE(p.x, 3 + 1e-12);
      EXPECT_GE(p.y, 10 - 1e-12);
      EXPECT_LE(p.y, 13 + 1e-12);
    }
  }
  // The corners of the patch end its border lines.
  const auto corner = [&](double u, double v) {
    const auto p = patch.evaluate(u, v);
    return glm::dvec2(p.x, p.z);
  };
  EXPECT_LT(glm::length(plot.extra_polylines[0].front() - corner(0, 0)), 1e-12);
  EXPECT_LT(glm::length(plot.extra_polylines[0].back() - corner(0, 1)), 1e-12);
  EXPECT_LT(glm::length(plot.extra_polylines[5].back() - corner(1, 1)), 1e-12);
}

TEST(CurvePlot, JointsAreDrawnOnlyWhenAskedAndOnlyWhereCurvesMeet) {
  const curves::BezierCurve2 a({{0, 0}, {1, 1}, {2, 1}});
  const curves::BezierCurve2 b({{2, 1}, {4, 1}, {5, 0}});  // G1 with a
  const curves::BezierCurve2 apart({{9, 9}, {10, 9}});
  const std::vector<PlotCurve> curves{plot_curve(a, "a"), plot_curve(b, "b"),
                                      plot_curve(apart, "apart")};
  const auto labels = [](const Figure& figure) {
    std::vector<std::string> texts;
    for (const auto& item : figure.items)
      if (const auto* l = std::get_if<Label>(&item)) texts.push_back(l->text);
    return texts;
  };
  PlotOptions options;
  auto texts = labels(plot_curves(curves, options));
  EXPECT_EQ(std::count(texts.begin(), texts.end(), "C0 G1"), 0);
  options.joints = true;
  texts = labels(plot_curves(curves, options));
  EXPECT_EQ(std::count(texts.begin(), texts.end(), "C0 G1"), 1);
  EXPECT_EQ(std::count(texts.begin(), texts.end(), "break"), 0);
}

}  // namespace
}  // namespace sightline::visibility
