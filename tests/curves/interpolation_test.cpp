#include <random>

#include <gtest/gtest.h>

#include "core/input_error.h"
#include "curves/catmull_rom.h"
#include "curves/continuity.h"
#include "curves/cubic_interpolation.h"
#include "random_curves.h"

namespace sightline::curves {
namespace {

TEST(CatmullRom, PassesThroughEveryPointAtIntegerParameters) {
  std::mt19937_64 rng(41);
  for (int count = 2; count <= 12; ++count) {
    const auto points = test::random_points<2>(rng, count);
    const auto curve = catmull_rom<2>(points);
    EXPECT_EQ(curve.domain(), std::make_pair(0.0, static_cast<double>(count - 1)));
    for (int i = 0; i < count; ++i) EXPECT_LT(glm::length(curve.evaluate(i) - points[i]), 1e-12);
  }
}

TEST(CatmullRom, TangentsAreCentralDifferencesAndC1) {
  const std::vector<glm::dvec2> q{{0, 0}, {1, 2}, {3, 3}, {4, 0}, {6, 1}};
  const auto curve = catmull_rom<2>(q);
  for (int i = 1; i < 4; ++i) {
    const auto right = curve.derivatives(i, 1);
    const auto left = curve.derivatives(std::nextafter(i, 0.0), 1);
    EXPECT_LT(glm::length(right[1] - 0.5 * (q[i + 1] - q[i - 1])), 1e-12);
    EXPECT_LT(glm::length(left[1] - right[1]), 1e-9);
  }
}

TEST(CubicInterpolation, PassesThroughEveryPointAtItsParameter) {
  std::mt19937_64 rng(42);
  for (auto kind :
       {Parametrization::chord_length, Parametrization::uniform, Parametrization::centripetal}) {
    for (int count = 2; count <= 40; count += 3) {
      SCOPED_TRACE(count);
      const auto points = test::random_points<3>(rng, count);
      std::vector<double> t;
      const auto curve = interpolate_cubic<3>(points, kind, &t);
      ASSERT_EQ(t.size(), points.size());
      for (int i = 0; i < count; ++i)
        EXPECT_LT(glm::length(curve.evaluate(t[i]) - points[i]), 1e-10);
    }
  }
}

TEST(CubicInterpolation, IsC2EverywhereInside) {
  std::mt19937_64 rng(43);
  const auto points = test::random_points<2>(rng, 9);
  const auto curve = interpolate_cubic<2>(points);
  EXPECT_EQ(curve.order(), 4);
  for (const auto& k : knot_continuity(curve.knots())) {
    EXPECT_EQ(k.parametric, 2);
    const auto left = curve.derivatives(std::nextafter(k.u, 0.0), 2);
    const auto right = curve.derivatives(k.u, 2);
    EXPECT_GE(classify_joint<2>(left, right, 1e-6).parametric, 2);
  }
}

TEST(CubicInterpolation, ReproducesAStraightLineExactly) {
  std::vector<glm::dvec2> points;
  for (int i = 0; i < 7; ++i) points.push_back({i * 1.5, 2.0 + i * 0.5});
  const auto curve = interpolate_cubic<2>(points);
  for (double u = 0; u <= 1.0; u += 0.01) {
    const auto p = curve.evaluate(u);
    EXPECT_NEAR(p.y, 2.0 + p.x / 3.0, 1e-12);
  }
}

TEST(CubicInterpolation, RejectsRepeatedPoints) {
  const std::vector<glm::dvec2> points{{0, 0}, {1, 1}, {1, 1}, {2, 0}};
  EXPECT_THROW(interpolate_cubic<2>(points), core::InputError);
}

}  // namespace
}  // namespace sightline::curves
