#include "curves/bspline_curve.h"

#include <random>

#include <gtest/gtest.h>

#include "core/input_error.h"
#include "curves/cox_de_boor.h"
#include "random_curves.h"

namespace sightline::curves {
namespace {

template <glm::length_t N>
glm::vec<N, double> blending_sum(const BSplineCurve<N>& curve, double u) {
  const auto levels = cox_de_boor(curve.knots(), u);
  glm::vec<N, double> numerator(0.0);
  double denominator = 0.0;
  for (std::size_t k = 0; k < curve.points().size(); ++k) {
    const double w = curve.is_rational() ? curve.weights()[k] : 1.0;
    numerator += levels[curve.order() - 1][k] * w * curve.points()[k];
    denominator += levels[curve.order() - 1][k] * w;
  }
  return numerator / denominator;
}

template <glm::length_t N>
double distance(const glm::vec<N, double>& a, const glm::vec<N, double>& b) {
  return glm::length(a - b);
}

TEST(BSplineCurve, DeBoorEqualsTheCoxDeBoorSum) {
  std::mt19937_64 rng(21);
  for (int trial = 0; trial < 300; ++trial) {
    SCOPED_TRACE(trial);
    const int order = 2 + trial % 7;
    const int count = order + trial % 8;
    const auto curve = test::random_bspline<3>(rng, count, order, trial % 3 == 0, trial % 2 == 0);
    const auto [a, b] = curve.domain();
    std::uniform_real_distribution<double> uniform(a, b);
    for (int s = 0; s < 5; ++s) {
      const double u = s == 0 ? b : uniform(rng);
      EXPECT_LT(distance<3>(curve.evaluate(u), blending_sum(curve, u)), 1e-11) << "u=" << u;
    }
  }
}

TEST(BSplineCurve, OpenCurvesInterpolateTheirEndPoints) {
  std::mt19937_64 rng(22);
  for (int trial = 0; trial < 60; ++trial) {
    const int order = 2 + trial % 6;
    const auto curve =
        test::random_bspline<2>(rng, order + trial % 5, order, trial % 2, trial % 3 == 0);
    const auto [a, b] = curve.domain();
    EXPECT_LT(distance<2>(curve.evaluate(a), curve.points().front()), 1e-12);
    EXPECT_LT(distance<2>(curve.evaluate(b), curve.points().back()), 1e-12);
  }
}

TEST(BSplineCurve, BatchEvaluationEqualsSingleEvaluation) {
  std::mt19937_64 rng(23);
  const auto curve = test::random_bspline<3>(rng, 40, 4, false, true);
  const auto [a, b] = curve.domain();
  std::vector<double> us;
  for (int i = 0; i <= 1000; ++i) us.push_back(a + (b - a) * i / 1000.0);
  us.push_back(a);  // out of order: the hint must not be trusted blindly
  std::vector<glm::dvec3> out(us.size());
  curve.evaluate(us, out);
  for (std::size_t i = 0; i < us.size(); ++i) EXPECT_EQ(out[i], curve.evaluate(us[i]));
}

TEST(BSplineCurve, DerivativesMatchFiniteDifferences) {
  std::mt19937_64 rng(24);
  for (int trial = 0; trial < 100; ++trial) {
    SCOPED_TRACE(trial);
    const int order = 3 + trial % 5;
    const auto curve = test::random_bspline<3>(rng, order + 3, order, trial % 2 == 0, true);
    const auto [a, b] = curve.domain();
    std::uniform_real_distribution<double> uniform(a, b);
    const double u = uniform(rng);
    const double h = 1e-6;
    const int span = curve.knots().find_span(u);
    if (u - h < curve.knots()[span] || u + h >= curve.knots()[span + 1]) continue;
    const auto d = curve.derivatives(u, 2);
    const auto lo = curve.evaluate(u - h), mid = curve.evaluate(u), hi = curve.evaluate(u + h);
    EXPECT_LT(distance<3>(d[0], mid), 1e-11);
    EXPECT_LT(distance<3>(d[1], (hi - lo) / (2 * h)), 1e-5 * std::max(1.0, glm::length(d[1])));
    EXPECT_LT(distance<3>(d[2], (hi - 2.0 * mid + lo) / (h * h)),
              2e-2 * std::max(1.0, glm::length(d[2])));
  }
}

TEST(BSplineCurve, KnotInsertionLeavesTheCurveUnchanged) {
  std::mt19937_64 rng(25);
  for (int trial = 0; trial < 200; ++trial) {
    SCOPED_TRACE(trial);
    const int order = 2 + trial % 6;
    const auto curve =
        test::random_bspline<2>(rng, order + 1 + trial % 6, order, trial % 2 == 0, trial % 3 != 0);
    const auto [a, b] = curve.domain();
    std::uniform_real_distribution<double> uniform(a, b);
    const double at = trial % 5 == 0 ? curve.knots()[order] : uniform(rng);
    const int times = std::min(order - curve.knots().multiplicity(at), 1 + trial % 3);
    if (times <= 0) continue;
    const auto refined = curve.insert_knot(at, times);
    EXPECT_EQ(refined.points().size(), curve.points().size() + times);
    EXPECT_EQ(refined.knots().multiplicity(at), curve.knots().multiplicity(at) + times);
    for (int s = 0; s <= 20; ++s) {
      const double u = a + (b - a) * s / 20.0;
      EXPECT_LT(distance<2>(refined.evaluate(u), curve.evaluate(u)), 1e-11) << "u=" << u;
    }
  }
}

TEST(BSplineCurve, PeriodicCurvesInsertAtTheDomainEnds) {
  const BSplineCurve2 curve({{0, 0}, {1, 2}, {3, 2}, {4, 0}}, KnotVector::periodic(4, 3));
  const auto refined = curve.insert_knot(4.0).insert_knot(2.0);
  for (double u = 2.0; u <= 4.0; u += 0.125) {
    EXPECT_LT(distance<2>(refined.evaluate(u), curve.evaluate(u)), 1e-14);
  }
}

TEST(BSplineCurve, BezierPiecesReproduceTheCurve) {
  std::mt19937_64 rng(26);
  for (int trial = 0; trial < 150; ++trial) {
    SCOPED_TRACE(trial);
    const int order = 2 + trial % 6;
    const bool periodic = trial % 4 == 0;
    std::optional<BSplineCurve3> curve;
    if (periodic) {
      const int count = order + trial % 5;
      curve.emplace(test::random_points<3>(rng, count), KnotVector::periodic(count, order),
                    trial % 2 ? test::random_weights(rng, count) : std::vector<double>{});
    } else {
      curve.emplace(test::random_bspline<3>(rng, order + trial % 7, order, trial % 2 == 1, true));
    }
    const auto pieces = curve->to_bezier();
    ASSERT_FALSE(pieces.empty());
    EXPECT_EQ(pieces.front().start, curve->domain().first);
    EXPECT_EQ(pieces.back().end, curve->domain().second);
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      const auto& piece = pieces[i];
      EXPECT_EQ(piece.curve.degree(), curve->degree());
      if (i > 0) {
        EXPECT_EQ(piece.start, pieces[i - 1].end);
      }
      for (double t : {0.0, 0.3, 0.5, 0.8, 1.0}) {
        const double u = piece.start + (piece.end - piece.start) * t;
        EXPECT_LT(distance<3>(piece.curve.evaluate(t), curve->evaluate(u)), 1e-10) << "u=" << u;
      }
    }
  }
}

TEST(BSplineCurve, NurbsCircleIsExact) {
  const double s = std::sqrt(0.5);
  const BSplineCurve2 circle(
      {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}, {1, 0}},
      KnotVector::nonuniform({0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4}, 9, 3),
      {1, s, 1, s, 1, s, 1, s, 1});
  for (int i = 0; i <= 400; ++i) EXPECT_NEAR(glm::length(circle.evaluate(i / 100.0)), 1.0, 1e-15);
}

TEST(BSplineCurve, RejectsAKnotVectorForAnotherCount) {
  EXPECT_THROW(BSplineCurve2({{0, 0}, {1, 1}, {2, 0}}, KnotVector::open(4, 3)), core::InputError);
  const BSplineCurve2 curve({{0, 0}, {1, 1}, {2, 0}}, KnotVector::open(3, 3));
  EXPECT_THROW(curve.insert_knot(1.5), core::InputError);
  EXPECT_THROW(curve.insert_knot(0.5, 4), core::InputError);
}

}  // namespace
}  // namespace sightline::curves
