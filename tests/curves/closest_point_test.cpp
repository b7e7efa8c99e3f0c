#include "curves/closest_point.h"

#include <random>

#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "curves/bernstein.h"
#include "curves/bernstein_roots.h"
#include "random_curves.h"

namespace sightline::curves {
namespace {

TEST(BernsteinRoots, FindsTheRootsOfAKnownPolynomial) {
  // (t - 0.2)(t - 0.5)(t - 0.9) in Bernstein form: the power coefficients
  // converted by b_k = sum_{i<=k} C(k,i)/C(3,i) a_i.
  const double a[4] = {-0.09, 0.73, -1.6, 1.0};  // -0.09 + 0.73 t - 1.6 t^2 + t^3
  std::vector<double> b(4, 0.0);
  for (int k = 0; k <= 3; ++k) {
    for (int i = 0; i <= k; ++i) b[k] += binomial(k, i) / binomial(3, i) * a[i];
  }
  const auto roots = bernstein_roots(b);
  ASSERT_EQ(roots.size(), 3u);
  EXPECT_NEAR(roots[0], 0.2, 1e-14);
  EXPECT_NEAR(roots[1], 0.5, 1e-14);
  EXPECT_NEAR(roots[2], 0.9, 1e-14);
}

TEST(BernsteinRoots, DoubleRootAndNoRoot) {
  // (t - 0.5)^2 = 0.25 - t + t^2: Bernstein coefficients 0.25, -0.25, 0.25.
  const auto roots = bernstein_roots(std::vector<double>{0.25, -0.25, 0.25});
  ASSERT_EQ(roots.size(), 1u);
  EXPECT_NEAR(roots[0], 0.5, 1e-7);
  EXPECT_TRUE(bernstein_roots(std::vector<double>{1, 2, 0.5}).empty());
}

// The global minimum by brute force: dense sampling then golden refinement
// around the best few samples.
template <glm::length_t N>
double brute_force_distance(const BSplineCurve<N>& curve, const glm::vec<N, double>& q) {
  const auto [a, b] = curve.domain();
  const int count = 20000;
  double best = INFINITY;
  for (int i = 0; i <= count; ++i) {
    best = std::min(best, glm::length(curve.evaluate(a + (b - a) * i / count) - q));
  }
  return best;
}

TEST(ClosestPoint, FindsTheGlobalMinimumOnRandomCurves) {
  std::mt19937_64 rng(71);
  for (int trial = 0; trial < 80; ++trial) {
    SCOPED_TRACE(trial);
    const int order = 2 + trial % 6;
    const auto curve =
        test::random_bspline<2>(rng, order + trial % 6, order, trial % 3 == 0, trial % 2 == 0);
    const glm::dvec2 q = test::random_points<2>(rng, 1, 12.0)[0];
    const auto found = closest_point(curve, q);
    EXPECT_NEAR(found.distance, glm::length(found.point - q), 1e-12);
    EXPECT_LT(glm::length(curve.evaluate(found.u) - found.point), 1e-9);
    const double brute = brute_force_distance(curve, q);
    EXPECT_LE(found.distance, brute + 1e-12);
    EXPECT_GT(found.distance, brute - 1e-3);  // the brute force is a sampled upper bound
  }
}

TEST(ClosestPoint, CentreOfACircleIsAtTheRadiusAndAPointOutsideProjects) {
  const double s = std::sqrt(0.5);
  const BSplineCurve2 circle(
      {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}, {1, 0}},
      KnotVector::nonuniform({0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4}, 9, 3),
      {1, s, 1, s, 1, s, 1, s, 1});
  EXPECT_NEAR(closest_point(circle, glm::dvec2(0, 0)).distance, 1.0, 1e-14);
  const auto outside = closest_point(circle, glm::dvec2(3, 4));
  EXPECT_NEAR(outside.distance, 4.0, 1e-12);
  EXPECT_NEAR(outside.point.x, 0.6, 1e-12);
  EXPECT_NEAR(outside.point.y, 0.8, 1e-12);
}

TEST(ClosestPoint, PrefersTheFarLobeWhenItIsNearer) {
  // An S-shaped cubic: a local minimum near the start, the global one near the
  // end. Newton from the start would stop at the wrong one.
  const BezierCurve2 curve({{0, 0}, {4, 4}, {-4, 4}, {0, 8}});
  const glm::dvec2 q(0.3, 7.0);
  const auto found = closest_point(curve, q);
  double brute = INFINITY;
  for (int i = 0; i <= 100000; ++i)
    brute = std::min(brute, glm::length(curve.evaluate(i / 1e5) - q));
  EXPECT_NEAR(found.distance, brute, 1e-8);
  EXPECT_GT(found.u, 0.5);
}

}  // namespace
}  // namespace sightline::curves
