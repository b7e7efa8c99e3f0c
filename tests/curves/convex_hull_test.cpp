#include "curves/convex_hull.h"

#include <random>

#include <gtest/gtest.h>

#include "curves/bezier_curve.h"
#include "random_curves.h"

namespace sightline::curves {
namespace {

TEST(ConvexHull, SquareWithInteriorAndCollinearPoints) {
  const std::vector<glm::dvec2> points{{0, 0}, {2, 0}, {1, 0}, {2, 2}, {0, 2}, {1, 1}, {0.5, 1.5}};
  const auto hull = convex_hull(points);
  EXPECT_EQ(hull, (std::vector<glm::dvec2>{{0, 0}, {2, 0}, {2, 2}, {0, 2}}));
  EXPECT_TRUE(hull_contains(hull, {1, 0}));
  EXPECT_TRUE(hull_contains(hull, {1, 1}));
  EXPECT_FALSE(hull_contains(hull, {2.0000001, 1}));
}

TEST(ConvexHull, BezierCurvesStayInsideTheHullOfTheirControlPoints) {
  std::mt19937_64 rng(51);
  for (int trial = 0; trial < 100; ++trial) {
    SCOPED_TRACE(trial);
    const int degree = 2 + trial % 8;
    const auto points = test::random_points<2>(rng, degree + 1);
    BezierCurve2 curve(points,
                       trial % 2 ? test::random_weights(rng, degree + 1) : std::vector<double>{});
    const auto hull = convex_hull(points);
    for (int s = 1; s < 50; ++s) {
      // Shrink toward the centroid by a hair so that rounding in evaluation
      // does not decide; the property is strict away from the boundary.
      const glm::dvec2 p = curve.evaluate(s / 50.0);
      glm::dvec2 centroid(0.0);
      for (const auto& q : hull) centroid += q / static_cast<double>(hull.size());
      EXPECT_TRUE(hull_contains(hull, p + 1e-9 * (centroid - p))) << "s=" << s;
    }
  }
}

TEST(ConvexHull, DegenerateSets) {
  EXPECT_TRUE(convex_hull(std::vector<glm::dvec2>{}).empty());
  const std::vector<glm::dvec2> line{{0, 0}, {1, 1}, {2, 2}};
  const auto hull = convex_hull(line);
  ASSERT_EQ(hull.size(), 2u);
  EXPECT_TRUE(hull_contains(hull, {1.5, 1.5}));
  EXPECT_FALSE(hull_contains(hull, {3, 3}));
}

}  // namespace
}  // namespace sightline::curves
