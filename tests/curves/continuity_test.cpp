#include "curves/continuity.h"

#include <gtest/gtest.h>

#include "curves/bezier_curve.h"

namespace sightline::curves {
namespace {

JointContinuity joint(const BezierCurve2& a, const BezierCurve2& b) {
  const auto left = a.derivatives(1.0, 2);
  const auto right = b.derivatives(0.0, 2);
  return classify_joint<2>(left, right);
}

TEST(Continuity, SplitCurveIsC2AtTheSplit) {
  const BezierCurve2 curve({{0, 0}, {1, 2}, {3, 3}, {4, 0}});
  const auto [a, b] = curve.subdivide(0.5);
  // Reparametrized halves: derivatives scale by 2 and 4 on both sides alike.
  const auto c = joint(a, b);
  EXPECT_EQ(c.parametric, 2);
  EXPECT_EQ(c.geometric, 2);
}

TEST(Continuity, ProportionalTangentsAreG1ButNotC1) {
  const BezierCurve2 a({{0, 0}, {1, 1}, {2, 1}});
  const BezierCurve2 b({{2, 1}, {4, 1}, {5, 0}});  // tangent (4,0) vs (2,0)
  const auto c = joint(a, b);
  EXPECT_EQ(c.parametric, 0);
  EXPECT_EQ(c.geometric, 1);
}

TEST(Continuity, ACornerIsOnlyC0) {
  const BezierCurve2 a({{0, 0}, {1, 1}, {2, 1}});
  const BezierCurve2 b({{2, 1}, {2, 2}, {3, 3}});
  const auto c = joint(a, b);
  EXPECT_EQ(c.parametric, 0);
  EXPECT_EQ(c.geometric, 0);
}

TEST(Continuity, AGapIsNotEvenC0) {
  const BezierCurve2 a({{0, 0}, {1, 1}});
  const BezierCurve2 b({{1, 1.5}, {2, 2}});
  EXPECT_EQ(joint(a, b).parametric, -1);
  EXPECT_EQ(joint(a, b).geometric, -1);
}

TEST(Continuity, EqualCurvatureWithScaledParameterIsG2NotC1) {
  // b is the continuation of a's circle-like shape with its parameter run
  // twice as fast: C' doubles, C'' quadruples, the curvature vector is equal.
  const BezierCurve2 curve({{0, 0}, {1, 2}, {3, 3}, {4, 0}});
  const auto [a, b] = curve.subdivide(0.5);
  const auto left = a.derivatives(1.0, 2);
  auto right = b.derivatives(0.0, 2);
  right[1] *= 2.0;
  right[2] *= 4.0;
  const auto c = classify_joint<2>(left, right);
  EXPECT_EQ(c.parametric, 0);
  EXPECT_EQ(c.geometric, 2);
}

TEST(Continuity, KnotMultiplicityGivesTheContinuity) {
  const auto knots = KnotVector::nonuniform({0, 0, 0, 0, 1, 2, 2, 3, 3, 3, 4, 4, 4, 4}, 10, 4);
  const auto report = knot_continuity(knots);
  ASSERT_EQ(report.size(), 3u);
  EXPECT_EQ(report[0].u, 1.0);
  EXPECT_EQ(report[0].parametric, 2);
  EXPECT_EQ(report[1].multiplicity, 2);
  EXPECT_EQ(report[1].parametric, 1);
  EXPECT_EQ(report[2].multiplicity, 3);
  EXPECT_EQ(report[2].parametric, 0);
}

}  // namespace
}  // namespace sightline::curves
