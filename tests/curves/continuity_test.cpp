#include "curves/continuity.h"

#include <gtest/gtest.h>

#include "curves/bezier_curve.h"
#include "curves/bspline_curve.h"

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

TEST(Continuity, KnotJointsOfGenericControlPointsFollowTheMultiplicity) {
  const auto knots = KnotVector::nonuniform({0, 0, 0, 0, 1, 2, 2, 3, 3, 3, 4, 4, 4, 4}, 10, 4);
  const BSplineCurve2 curve(
      {{0, 0}, {1, 2}, {2, 3}, {3, 1}, {4, 2.5}, {5, 0.5}, {6, 3}, {7, 1}, {8, 2}, {9, 0}}, knots);
  const auto joints = knot_joints(curve);
  const auto expected = knot_continuity(knots);
  ASSERT_EQ(joints.size(), expected.size());
  for (std::size_t i = 0; i < joints.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(joints[i].u, expected[i].u);
    EXPECT_EQ(joints[i].continuity.parametric, expected[i].parametric);
    EXPECT_EQ(joints[i].continuity.geometric, expected[i].parametric);
    EXPECT_LT(glm::length(joints[i].point - curve.evaluate(joints[i].u)), 1e-12);
  }
}

TEST(Continuity, TripleKnotWithCollinearNeighboursIsG1ButNotC1) {
  // Order 4 with a triple knot at u = 1: the curve passes through p_3, and
  // p_2, p_3, p_4 lie on the line y = 1 with |p_3 - p_2| = 1, |p_4 - p_3| = 3.
  const auto knots = KnotVector::nonuniform({0, 0, 0, 0, 1, 1, 1, 2, 2, 2, 2}, 7, 4);
  const BSplineCurve2 curve({{0, 0}, {1, 2}, {2, 1}, {3, 1}, {6, 1}, {7, 3}, {8, 0}}, knots);
  const auto joints = knot_joints(curve);
  ASSERT_EQ(joints.size(), 1u);
  EXPECT_EQ(joints[0].u, 1.0);
  EXPECT_LT(glm::length(joints[0].point - glm::dvec2(3, 1)), 1e-12);
  EXPECT_EQ(joints[0].continuity.parametric, 0);
  EXPECT_EQ(joints[0].continuity.geometric, 1);
}

TEST(Continuity, TheNurbsCircleIsC1AndG2AtItsDoubleKnots) {
  // The nine-point circle: by multiplicity only C0, but each quarter is
  // symmetric with speed 2 w_1 |p_1 - p_0| = sqrt(2) at both ends, and a
  // circle's curvature is the same everywhere. Its tangential acceleration
  // changes sign at the joints, so it is not C2.
  const double s = std::sqrt(0.5);
  const BSplineCurve2 circle(
      {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}, {1, 0}},
      KnotVector::nonuniform({0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4}, 9, 3),
      {1, s, 1, s, 1, s, 1, s, 1});
  const auto joints = knot_joints(circle);
  ASSERT_EQ(joints.size(), 3u);
  for (const auto& j : joints) {
    SCOPED_TRACE(j.u);
    EXPECT_NEAR(glm::length(j.point), 1.0, 1e-14);
    EXPECT_EQ(j.continuity.parametric, 1);
    EXPECT_EQ(j.continuity.geometric, 2);
  }
}

TEST(Continuity, JointsBetweenCurvesAreThoseOfTheirEnds) {
  const BezierCurve2 a({{0, 0}, {1, 1}, {2, 1}});
  const BezierCurve2 g1({{2, 1}, {4, 1}, {5, 0}});
  const BezierCurve2 corner({{2, 1}, {2, 2}, {3, 3}});
  EXPECT_EQ(classify_joint(to_bspline(a), to_bspline(g1)).parametric, 0);
  EXPECT_EQ(classify_joint(to_bspline(a), to_bspline(g1)).geometric, 1);
  EXPECT_EQ(classify_joint(to_bspline(a), to_bspline(corner)).geometric, 0);
  EXPECT_EQ(classify_joint(to_bspline(g1), to_bspline(a)).parametric, -1);
}

}  // namespace
}  // namespace sightline::curves
