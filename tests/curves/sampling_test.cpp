#include "curves/sampling.h"

#include <random>

#include <gtest/gtest.h>

#include "random_curves.h"

namespace sightline::curves {
namespace {

template <glm::length_t N>
double distance_to_segment(const glm::vec<N, double>& p, const glm::vec<N, double>& a,
                           const glm::vec<N, double>& b) {
  const auto ab = b - a;
  const double t =
      glm::dot(ab, ab) > 0 ? std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * ab));
}

TEST(Sampling, UniformSamplesSpanTheDomain) {
  const BSplineCurve2 curve({{0, 0}, {1, 2}, {3, 2}, {4, 0}}, KnotVector::periodic(4, 3));
  const auto samples = sample_uniform(curve, 5);
  ASSERT_EQ(samples.size(), 5u);
  EXPECT_EQ(samples.front().u, 2.0);
  EXPECT_EQ(samples.back().u, 4.0);
  EXPECT_EQ(samples[2].u, 3.0);
  EXPECT_EQ(samples[2].point, curve.evaluate(3.0));
}

TEST(Sampling, AdaptiveChordsStayWithinTheToleranceEverywhere) {
  std::mt19937_64 rng(61);
  for (int trial = 0; trial < 60; ++trial) {
    SCOPED_TRACE(trial);
    const int order = 2 + trial % 6;
    const auto curve =
        test::random_bspline<3>(rng, order + trial % 7, order, trial % 2 == 0, trial % 3 != 0);
    const double tolerance = trial % 2 ? 1e-2 : 1e-3;
    const auto samples = sample_adaptive(curve, tolerance);
    ASSERT_GE(samples.size(), 2u);
    for (std::size_t i = 1; i < samples.size(); ++i) ASSERT_LT(samples[i - 1].u, samples[i].u);
    EXPECT_EQ(samples.front().u, curve.domain().first);
    EXPECT_EQ(samples.back().u, curve.domain().second);
    // Densely between samples, not just at them: every curve point is within
    // the tolerance of its chord.
    double worst = 0.0;
    for (std::size_t i = 1; i < samples.size(); ++i) {
      for (int s = 1; s < 16; ++s) {
        const double u = samples[i - 1].u + (samples[i].u - samples[i - 1].u) * s / 16.0;
        worst = std::max(worst, distance_to_segment<3>(curve.evaluate(u), samples[i - 1].point,
                                                       samples[i].point));
      }
      EXPECT_LT(glm::length(samples[i].point - curve.evaluate(samples[i].u)), 1e-9);
    }
    EXPECT_LE(worst, tolerance * (1 + 1e-9));
  }
}

TEST(Sampling, FinerToleranceGivesMoreSamples) {
  const BezierCurve2 curve({{0, 0}, {1, 3}, {3, -2}, {4, 1}});
  const auto coarse = sample_adaptive(curve, 1e-2);
  const auto fine = sample_adaptive(curve, 1e-4);
  EXPECT_GT(fine.size(), 4 * coarse.size());
  // A straight Bezier curve needs one chord.
  const BezierCurve2 line({{0, 0}, {1, 1}, {2, 2}, {3, 3}});
  EXPECT_EQ(sample_adaptive(line, 1e-6).size(), 2u);
}

}  // namespace
}  // namespace sightline::curves

namespace sightline::curves {
namespace {

TEST(Sampling, ToleranceBelowRoundingStillTerminates) {
  // 1e-12 at coordinates of 1e12 is below one ulp: the tolerance is raised to
  // 1e-10 of the coordinates instead of splitting 2^40 times.
  const BezierCurve2 curve({{0, 0}, {1e12, 3e12}, {3e12, -2e12}, {4e12, 1e12}});
  const auto samples = sample_adaptive(curve, 1e-12);
  EXPECT_GT(samples.size(), 100u);
  EXPECT_LT(samples.size(), 1000000u);
  // Coordinates that overflow end the subdivision too.
  const BezierCurve2 huge({{0, 0}, {1.7e308, 1.7e308}, {-1.7e308, 1.7e308}, {0, 0}});
  EXPECT_LT(sample_adaptive(huge, 1e-3).size(), 100000u);
}

TEST(Sampling, ToleranceIsRaisedByTheWholeCurvesExtentNotEachPieces) {
  // Found by fuzz_curve_json: one control point at 5.6e10, the others near 1.
  // Raised piece by piece, the tolerance stayed 1e-3 on the pieces near 1 and
  // the subdivision ran for seconds; raised by the curve's extent, it is 5.6
  // everywhere, which the chord meets (the inner points lie within 2 of it).
  const BezierCurve3 curve({{5.6e10, 0, 0}, {1, 1, 0}, {2, 0, 1}, {1, 1, 1}});
  ASSERT_LT(chord_deviation_bound(curve), 5.6);
  const auto samples = sample_adaptive(curve, 1e-3);
  ASSERT_EQ(samples.size(), 2u);
  EXPECT_EQ(samples.back().u, 1.0);
}

}  // namespace
}  // namespace sightline::curves
