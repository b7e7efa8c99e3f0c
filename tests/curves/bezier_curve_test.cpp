#include "curves/bezier_curve.h"

#include <random>

#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "core/input_error.h"
#include "curves/bernstein.h"
#include "random_curves.h"

namespace sightline::curves {
namespace {

template <glm::length_t N>
glm::vec<N, double> bernstein_sum(const BezierCurve<N>& curve, double u) {
  const int n = curve.degree();
  glm::vec<N, double> numerator(0.0);
  double denominator = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double w = curve.is_rational() ? curve.weights()[k] : 1.0;
    numerator += bernstein(k, n, u) * w * curve.points()[k];
    denominator += bernstein(k, n, u) * w;
  }
  return numerator / denominator;
}

template <glm::length_t N>
double distance(const glm::vec<N, double>& a, const glm::vec<N, double>& b) {
  return glm::length(a - b);
}

TEST(BezierCurve, DeCasteljauEqualsTheBernsteinSum) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int trial = 0; trial < 300; ++trial) {
    SCOPED_TRACE(trial);
    const int degree = 1 + trial % 12;
    const bool rational = trial % 3 == 0;
    BezierCurve3 curve(test::random_points<3>(rng, degree + 1),
                       rational ? test::random_weights(rng, degree + 1) : std::vector<double>{});
    const double u = uniform(rng);
    EXPECT_LT(distance<3>(curve.evaluate(u), bernstein_sum(curve, u)), 1e-12);
  }
}

TEST(BezierCurve, InterpolatesItsEndPoints) {
  std::mt19937_64 rng(2);
  for (int trial = 0; trial < 50; ++trial) {
    const int degree = 1 + trial % 9;
    BezierCurve2 curve(test::random_points<2>(rng, degree + 1),
                       trial % 2 ? test::random_weights(rng, degree + 1) : std::vector<double>{});
    EXPECT_LT(distance<2>(curve.evaluate(0.0), curve.points().front()), 1e-14);
    EXPECT_LT(distance<2>(curve.evaluate(1.0), curve.points().back()), 1e-13);
  }
}

TEST(BezierCurve, DerivativesMatchFiniteDifferences) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> uniform(0.1, 0.9);
  for (int trial = 0; trial < 100; ++trial) {
    SCOPED_TRACE(trial);
    const int degree = 2 + trial % 8;
    const bool rational = trial % 2 == 0;
    BezierCurve3 curve(test::random_points<3>(rng, degree + 1),
                       rational ? test::random_weights(rng, degree + 1) : std::vector<double>{});
    const double u = uniform(rng);
    const double h = 1e-5;
    const auto d = curve.derivatives(u, 2);
    const auto lo = curve.evaluate(u - h), mid = curve.evaluate(u), hi = curve.evaluate(u + h);
    EXPECT_LT(distance<3>(d[0], mid), 1e-12);
    const auto fd1 = (hi - lo) / (2 * h);
    const auto fd2 = (hi - 2.0 * mid + lo) / (h * h);
    EXPECT_LT(distance<3>(d[1], fd1), 1e-5 * std::max(1.0, glm::length(d[1])));
    EXPECT_LT(distance<3>(d[2], fd2), 1e-3 * std::max(1.0, glm::length(d[2])));
  }
}

TEST(BezierCurve, HodographIsTheDerivative) {
  std::mt19937_64 rng(4);
  for (int trial = 0; trial < 50; ++trial) {
    const int degree = 1 + trial % 10;
    BezierCurve2 curve(test::random_points<2>(rng, degree + 1));
    const auto hodograph = curve.hodograph();
    EXPECT_EQ(hodograph.degree(), degree - 1);
    for (double u : {0.0, 0.3, 0.77, 1.0}) {
      EXPECT_LT(distance<2>(hodograph.evaluate(u), curve.derivatives(u, 1)[1]), 1e-11);
      if (degree >= 2) {
        EXPECT_LT(distance<2>(hodograph.hodograph().evaluate(u), curve.derivatives(u, 2)[2]),
                  1e-10);
      }
    }
  }
}

TEST(BezierCurve, DerivativesAboveTheDegreeVanish) {
  BezierCurve2 curve({{0, 0}, {1, 2}, {3, 1}});
  const auto d = curve.derivatives(0.4, 4);
  EXPECT_EQ(d[3], glm::dvec2(0.0));
  EXPECT_EQ(d[4], glm::dvec2(0.0));
  EXPECT_EQ(d[2], glm::dvec2(2.0 * (glm::dvec2(3, 1) - 2.0 * glm::dvec2(1, 2))));
}

TEST(BezierCurve, SubdivisionLeavesTheCurveUnchanged) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> uniform(0.05, 0.95);
  for (int trial = 0; trial < 100; ++trial) {
    SCOPED_TRACE(trial);
    const int degree = 1 + trial % 10;
    BezierCurve3 curve(test::random_points<3>(rng, degree + 1),
                       trial % 2 ? test::random_weights(rng, degree + 1) : std::vector<double>{});
    const double at = uniform(rng);
    const auto [left, right] = curve.subdivide(at);
    for (double t : {0.0, 0.25, 0.6, 1.0}) {
      EXPECT_LT(distance<3>(left.evaluate(t), curve.evaluate(at * t)), 1e-11);
      EXPECT_LT(distance<3>(right.evaluate(t), curve.evaluate(at + (1 - at) * t)), 1e-11);
    }
  }
}

TEST(BezierCurve, DegreeElevationLeavesTheCurveUnchanged) {
  std::mt19937_64 rng(6);
  for (int trial = 0; trial < 100; ++trial) {
    SCOPED_TRACE(trial);
    const int degree = 1 + trial % 10;
    BezierCurve2 curve(test::random_points<2>(rng, degree + 1),
                       trial % 2 ? test::random_weights(rng, degree + 1) : std::vector<double>{});
    auto elevated = curve.elevate_degree().elevate_degree();
    EXPECT_EQ(elevated.degree(), degree + 2);
    for (double t : {0.0, 0.1, 0.5, 0.9, 1.0}) {
      EXPECT_LT(distance<2>(elevated.evaluate(t), curve.evaluate(t)), 1e-11);
    }
  }
}

TEST(BezierCurve, RationalQuadraticDrawsAnExactQuarterCircle) {
  const double s = std::sqrt(0.5);
  BezierCurve2 arc({{1, 0}, {1, 1}, {0, 1}}, {1, s, 1});
  for (int i = 0; i <= 20; ++i) EXPECT_NEAR(glm::length(arc.evaluate(i / 20.0)), 1.0, 1e-15);
}

TEST(BezierCurve, RejectsBadWeightsAndCoordinates) {
  EXPECT_THROW(BezierCurve2({{0, 0}, {1, 1}}, {1, 0}), core::InputError);
  EXPECT_THROW(BezierCurve2({{0, 0}, {1, 1}}, {1}), core::InputError);
  EXPECT_THROW(BezierCurve2({{0, 0}, {1, NAN}}), core::InputError);
  EXPECT_THROW(BezierCurve2({{0, 0}, {1, INFINITY}}), core::InputError);
  try {
    BezierCurve2({{0, 0}, {1, 1}, {2, 0}}, {1, -2, 1});
    FAIL() << "a negative weight was accepted";
  } catch (const core::InputError& error) {
    EXPECT_STREQ(error.what(),
                 "weights[1] = -2 is not a finite positive number; weights must be positive");
  }
}

}  // namespace
}  // namespace sightline::curves
