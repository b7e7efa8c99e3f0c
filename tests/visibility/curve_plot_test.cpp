#include "visibility/curve_plot.h"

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

}  // namespace
}  // namespace sightline::visibility
