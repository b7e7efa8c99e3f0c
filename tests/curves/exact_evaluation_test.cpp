// Bezier and B-spline evaluation against exact rational arithmetic (GMP): the
// Bernstein sum and the Cox-de Boor recursion evaluated with no rounding at
// all, for degrees up to 20, polynomial and rational.
#include <gmpxx.h>

#include <random>

#include <gtest/gtest.h>

#include "curves/bezier_curve.h"
#include "curves/bspline_curve.h"
#include "random_curves.h"

namespace sightline::curves {
namespace {

mpq_class exact(double v) {
  return mpq_class(v);
}

mpq_class exact_binomial(int n, int k) {
  mpz_class result;
  mpz_bin_uiui(result.get_mpz_t(), n, k);
  return mpq_class(result);
}

mpq_class power(const mpq_class& x, int e) {
  mpq_class result = 1;
  for (int i = 0; i < e; ++i) result *= x;
  return result;
}

// C(u) of a Bezier curve, exactly.
std::vector<mpq_class> exact_bezier(const BezierCurve3& curve, double u) {
  const int n = curve.degree();
  const mpq_class t = exact(u), s = 1 - t;
  std::vector<mpq_class> numerator(3, 0);
  mpq_class denominator = 0;
  for (int k = 0; k <= n; ++k) {
    const mpq_class w = curve.is_rational() ? exact(curve.weights()[k]) : mpq_class(1);
    const mpq_class b = exact_binomial(n, k) * power(t, k) * power(s, n - k) * w;
    for (int c = 0; c < 3; ++c) numerator[c] += b * exact(curve.points()[k][c]);
    denominator += b;
  }
  for (auto& v : numerator) v /= denominator;
  return numerator;
}

// C(u) of a B-spline by the Cox-de Boor recursion, exactly; the span holding
// u is [u_j, u_{j+1}) except at the domain end (the last non-empty span).
std::vector<mpq_class> exact_bspline(const BSplineCurve3& curve, double u) {
  const auto& kv = curve.knots();
  const int m = kv.size();
  const int d = kv.order();
  const mpq_class t = exact(u);
  std::vector<mpq_class> basis(m - 1, 0);
  const int span = kv.find_span(u);
  basis[span] = 1;
  for (int r = 2; r <= d; ++r) {
    std::vector<mpq_class> next(m - r, 0);
    for (int k = 0; k < m - r; ++k) {
      const mpq_class a = exact(kv[k + r - 1]) - exact(kv[k]);
      const mpq_class b = exact(kv[k + r]) - exact(kv[k + 1]);
      if (a != 0) next[k] += (t - exact(kv[k])) / a * basis[k];
      if (b != 0) next[k] += (exact(kv[k + r]) - t) / b * basis[k + 1];
    }
    basis = std::move(next);
  }
  std::vector<mpq_class> numerator(3, 0);
  mpq_class denominator = 0;
  for (std::size_t k = 0; k < curve.points().size(); ++k) {
    const mpq_class w = curve.is_rational() ? exact(curve.weights()[k]) : mpq_class(1);
    for (int c = 0; c < 3; ++c) numerator[c] += basis[k] * w * exact(curve.points()[k][c]);
    denominator += basis[k] * w;
  }
  for (auto& v : numerator) v /= denominator;
  return numerator;
}

// The largest error, relative to the size of the control points (the scale at
// which a coordinate can be known: |C(u)| itself may be near 0 by cancellation).
double relative_error(const glm::dvec3& approximate, const std::vector<mpq_class>& truth,
                      std::span<const glm::dvec3> points) {
  double scale = 0.0;
  for (const auto& p : points) scale = std::max(scale, glm::length(p));
  double error = 0.0;
  for (int c = 0; c < 3; ++c) {
    const mpq_class difference = exact(approximate[c]) - truth[c];
    error = std::max(error, std::abs(difference.get_d()));
  }
  return error / scale;
}

TEST(ExactEvaluation, DeCasteljauAgreesWithExactArithmeticUpToDegreeTwenty) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  double worst = 0.0;
  for (int degree = 1; degree <= 20; ++degree) {
    for (int trial = 0; trial < 6; ++trial) {
      SCOPED_TRACE(degree * 100 + trial);
      const bool rational = trial % 2 == 1;
      BezierCurve3 curve(test::random_points<3>(rng, degree + 1),
                         rational ? test::random_weights(rng, degree + 1) : std::vector<double>{});
      for (int s = 0; s < 4; ++s) {
        const double u = uniform(rng);
        const double error =
            relative_error(curve.evaluate(u), exact_bezier(curve, u), curve.points());
        worst = std::max(worst, error);
        EXPECT_LT(error, 1e-12) << "degree " << degree << " u=" << u;
        const double d0 =
            relative_error(curve.derivatives(u, 2)[0], exact_bezier(curve, u), curve.points());
        EXPECT_LT(d0, 1e-12);
      }
    }
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
}

TEST(ExactEvaluation, DeBoorAgreesWithExactArithmeticUpToDegreeTwenty) {
  std::mt19937_64 rng(32);
  double worst = 0.0;
  for (int order = 2; order <= 21; ++order) {
    for (int trial = 0; trial < 6; ++trial) {
      SCOPED_TRACE(order * 100 + trial);
      const int count = order + trial * 2;
      const auto curve = test::random_bspline<3>(rng, count, order, trial % 2 == 1, trial % 3 != 0);
      const auto [a, b] = curve.domain();
      std::uniform_real_distribution<double> uniform(a, b);
      for (int s = 0; s < 4; ++s) {
        const double u = s == 0 ? b : uniform(rng);
        const double error =
            relative_error(curve.evaluate(u), exact_bspline(curve, u), curve.points());
        worst = std::max(worst, error);
        EXPECT_LT(error, 1e-12) << "order " << order << " u=" << u;
        const double d0 =
            relative_error(curve.derivatives(u, 1)[0], exact_bspline(curve, u), curve.points());
        EXPECT_LT(d0, 1e-12);
      }
    }
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
}

}  // namespace
}  // namespace sightline::curves
