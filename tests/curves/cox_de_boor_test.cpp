#include "curves/cox_de_boor.h"

#include <random>

#include <gtest/gtest.h>

#include "random_curves.h"

namespace sightline::curves {
namespace {

TEST(CoxDeBoor, PeriodicQuadraticMatchesTheWorkedExample) {
  // Four control points, order 3, knots {0, ..., 6}: B_{0,3} is u^2/2 on
  // [0,1], (u(2-u) + (3-u)(u-1))/2 on [1,2], (3-u)^2/2 on [2,3], and 0
  // elsewhere; B_{k,3}(u) = B_{0,3}(u - k).
  const auto knots = KnotVector::periodic(4, 3);
  auto b0 = [](double u) {
    if (u >= 0 && u < 1) return u * u / 2;
    if (u >= 1 && u < 2) return (u * (2 - u) + (3 - u) * (u - 1)) / 2;
    if (u >= 2 && u < 3) return (3 - u) * (3 - u) / 2;
    return 0.0;
  };
  for (int i = 0; i <= 600; ++i) {
    const double u = i / 100.0;
    if (u == 4.0) continue;  // the end of the domain takes the left limit; below
    const auto levels = cox_de_boor(knots, u);
    for (int k = 0; k < 4; ++k)
      EXPECT_NEAR(levels[2][k], b0(u - k), 1e-14) << "u=" << u << " k=" << k;
  }
  // At the domain end u = 4: the limit from the left.
  const auto end = cox_de_boor(knots, 4.0);
  EXPECT_NEAR(end[2][1], 0.0, 1e-15);
  EXPECT_NEAR(end[2][2], 0.5, 1e-15);
  EXPECT_NEAR(end[2][3], 0.5, 1e-15);
  EXPECT_EQ(end[0][3], 1.0);  // span [3, 4) holds u = 4 from the left
  EXPECT_EQ(end[0][4], 0.0);
}

TEST(CoxDeBoor, EveryLevelHasTheRightCount) {
  const auto levels = cox_de_boor(KnotVector::open(6, 4), 1.5);
  ASSERT_EQ(levels.size(), 4u);
  for (int r = 1; r <= 4; ++r) EXPECT_EQ(levels[r - 1].size(), static_cast<std::size_t>(6 + 4 - r));
}

TEST(CoxDeBoor, OpenCurveBlendingEndsAtOne) {
  const auto knots = KnotVector::open(5, 3);
  const auto start = blending_values(knots, 0.0);
  const auto end = blending_values(knots, 3.0);
  EXPECT_EQ(start, (std::vector<double>{1, 0, 0, 0, 0}));
  EXPECT_EQ(end, (std::vector<double>{0, 0, 0, 0, 1}));
}

TEST(CoxDeBoor, TriangularSchemeAgreesWithTheRecursion) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 200; ++trial) {
    SCOPED_TRACE(trial);
    const int order = 2 + trial % 6;
    const int count = order + trial % 9;
    const auto knots = KnotVector::nonuniform(test::random_knots(rng, count, order), count, order);
    const auto [a, b] = knots.domain();
    std::uniform_real_distribution<double> uniform(a, b);
    for (int s = 0; s < 10; ++s) {
      const double u = s == 0 ? b : uniform(rng);
      const auto levels = cox_de_boor(knots, u);
      const auto fast = blending_values(knots, u);
      for (int k = 0; k < count; ++k) EXPECT_NEAR(fast[k], levels[order - 1][k], 1e-13);
    }
  }
}

TEST(CoxDeBoor, PartitionOfUnityNonNegativityAndLocalSupport) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    SCOPED_TRACE(trial);
    const int order = 2 + trial % 7;
    const int count = order + trial % 11;
    const auto knots = KnotVector::nonuniform(test::random_knots(rng, count, order), count, order);
    const auto [a, b] = knots.domain();
    std::uniform_real_distribution<double> uniform(a, b);
    for (int s = 0; s < 10; ++s) {
      const double u = uniform(rng);
      const auto all = blending_values(knots, u);
      double sum = 0.0;
      for (int k = 0; k < count; ++k) {
        EXPECT_GE(all[k], 0.0);
        // Local support: B_{k,d} vanishes outside [u_k, u_{k+d}).
        if (u < knots[k] || u >= knots[k + order]) {
          EXPECT_EQ(all[k], 0.0) << "k=" << k;
        }
        sum += all[k];
      }
      EXPECT_NEAR(sum, 1.0, 1e-13);
    }
  }
}

TEST(CoxDeBoor, DerivativesMatchFiniteDifferences) {
  std::mt19937_64 rng(9);
  for (int trial = 0; trial < 100; ++trial) {
    SCOPED_TRACE(trial);
    const int order = 3 + trial % 5;
    const int count = order + 2 + trial % 5;
    const auto knots = KnotVector::nonuniform(test::random_knots(rng, count, order), count, order);
    const auto [a, b] = knots.domain();
    std::uniform_real_distribution<double> uniform(a, b);
    const double u = uniform(rng);
    const int span = knots.find_span(u);
    const double h = 1e-6;
    if (u - h < knots[span] || u + h >= knots[span + 1]) continue;  // stay inside the span
    const auto d = nonzero_basis_derivatives(knots, span, u, 2);
    std::vector<double> lo(order), hi(order), mid(order);
    nonzero_basis(knots, span, u - h, lo);
    nonzero_basis(knots, span, u + h, hi);
    nonzero_basis(knots, span, u, mid);
    for (int i = 0; i < order; ++i) {
      EXPECT_NEAR(d[0][i], mid[i], 1e-14);
      EXPECT_NEAR(d[1][i], (hi[i] - lo[i]) / (2 * h), 1e-6 * std::max(1.0, std::abs(d[1][i])));
      EXPECT_NEAR(d[2][i], (hi[i] - 2 * mid[i] + lo[i]) / (h * h),
                  1e-3 * std::max(1.0, std::abs(d[2][i])));
    }
  }
}

}  // namespace
}  // namespace sightline::curves
