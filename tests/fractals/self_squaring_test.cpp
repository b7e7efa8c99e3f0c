// Self-squaring fractals: escape times against hand-computed orbits, the
// smooth value's continuity, the interior shortcuts against iteration, and
// Julia sets by inverse iteration on the escape-time boundary.
#include <cmath>

#include <gtest/gtest.h>

#include "core/input_error.h"
#include "fractals/escape_time.h"
#include "fractals/inverse_iteration.h"
#include "fractals/point_density.h"

namespace sightline::fractals {
namespace {

TEST(EscapeTime, MatchesHandComputedOrbits) {
  const EscapeOptions options;  // bailout 256
  // c = 1: 0, 1, 2, 5, 26, 677 escapes at n = 5: nu = 5 - log2(log 677 / log 256).
  EXPECT_NEAR(smooth_escape({0, 0}, {1, 0}, options),
              5.0 - std::log2(std::log(677.0) / std::log(256.0)), 1e-12);
  // c = 0 and c = -2 (0, -2, 2, 2, ...) stay bounded; c = -2.01 escapes.
  EXPECT_EQ(smooth_escape({0, 0}, {0, 0}, options), -1.0);
  EXPECT_EQ(smooth_escape({0, 0}, {-2, 0}, options), -1.0);
  EXPECT_GT(smooth_escape({0, 0}, {-2.01, 0}, options), 0.0);
  // Julia set of c = 0 is the unit circle: |z| = 1.01 escapes, 0.99 does not.
  EXPECT_GT(smooth_escape({1.01, 0}, {0, 0}, options), 0.0);
  EXPECT_EQ(smooth_escape({0, 0.99}, {0, 0}, options), -1.0);
}

TEST(EscapeTime, SmoothValueIsContinuousAcrossIterationBands) {
  // Along the real axis beyond c = 1/4 the integer escape count jumps; nu must not.
  const EscapeOptions options;
  double previous = smooth_escape({0, 0}, {0.3, 0}, options);
  for (int k = 1; k <= 2000; ++k) {
    const double c = 0.3 + k * 1e-3;
    const double nu = smooth_escape({0, 0}, {c, 0}, options);
    EXPECT_LT(std::abs(nu - previous), 0.25) << c;
    previous = nu;
  }
}

TEST(Mandelbrot, InteriorShortcutsAgreeWithIteration) {
  const PlaneView view{{-0.6, 0.0}, 2.6, 160, 120};
  const EscapeOptions options{2000, 256.0};
  const auto image = mandelbrot(view, options);
  int inside = 0;
  for (int y = 0; y < view.height; ++y) {
    for (int x = 0; x < view.width; ++x) {
      const glm::dvec2 c = view.to_plane(x + 0.5, y + 0.5);
      ASSERT_FLOAT_EQ(image.at(x, y), float(smooth_escape({0, 0}, c, options)))
          << c.x << "," << c.y;
      inside += image.at(x, y) < 0.0f;
    }
  }
  // The set's area is about 1.5066 of the window's 2.6 x 3.47.
  EXPECT_NEAR(inside * view.pixel_size() * view.pixel_size(), 1.5066, 0.08);
}

TEST(Mandelbrot, RefusesWindowsBeyondDoublePrecisionAndBadSizes) {
  EXPECT_THROW(mandelbrot({{-0.743, 0.131}, 1e-16, 100, 100}), core::InputError);
  EXPECT_THROW(mandelbrot({{0, 0}, -1.0, 100, 100}), core::InputError);
  EXPECT_THROW(mandelbrot({{0, 0}, 1.0, 0, 100}), core::InputError);
  EXPECT_THROW(mandelbrot({{NAN, 0}, 1.0, 10, 10}), core::InputError);
  EXPECT_THROW(mandelbrot({{0, 0}, 1.0, 10, 10}, {0, 256.0}), core::InputError);
}

TEST(PlaneView, MapsPixelCentresAndBack) {
  const PlaneView view{{-0.5, 0.25}, 2.0, 400, 200};
  const glm::dvec2 centre = view.to_plane(200, 100);
  EXPECT_EQ(centre, glm::dvec2(-0.5, 0.25));
  // Top-left corner: x = centre - width/2, y = centre + height/2 (y up the image).
  EXPECT_EQ(view.to_plane(0, 0), glm::dvec2(-2.5, 1.25));
  const glm::dvec2 back = view.to_image(view.to_plane(17.5, 33.5));
  EXPECT_NEAR(back.x, 17.5, 1e-12);
  EXPECT_NEAR(back.y, 33.5, 1e-12);
}

TEST(JuliaInverseIteration, OfZeroIsTheUnitCircle) {
  for (const auto& z : julia_inverse_iteration({0, 0}, {5000, 3}))
    EXPECT_NEAR(glm::length(z), 1.0, 1e-12);
}

TEST(JuliaInverseIteration, PointsLieOnTheEscapeTimeBoundary) {
  // Every point of the backward orbit has, within a small disc, points that
  // escape and points that do not: it lies on the boundary of the filled
  // Julia set that escape time draws (c = -1, the basilica; c = -0.12+0.75i,
  // Douady's rabbit).
  const EscapeOptions options{4000, 256.0};
  for (const glm::dvec2 c : {glm::dvec2(-1.0, 0.0), glm::dvec2(-0.12, 0.75)}) {
    SCOPED_TRACE(c.x);
    const auto random = julia_inverse_iteration(c, {10000, 5});
    const auto modified = julia_modified_inverse_iteration(c, {{0, 0}, 3.0, 200, 150}, 2);
    std::vector<glm::dvec2> points = random;
    points.insert(points.end(), modified.begin(), modified.end());
    int checked = 0, on_boundary = 0;
    for (std::size_t k = 0; k < points.size(); k += 100, ++checked) {
      bool escapes = false, stays = smooth_escape(points[k], c, options) < 0.0;
      for (int s = 0; s < 32; ++s) {
        const double angle = s * 2.0 * 3.141592653589793 / 32;
        for (double r : {2e-3, 5e-3}) {
          const glm::dvec2 z = points[k] + r * glm::dvec2(std::cos(angle), std::sin(angle));
          (smooth_escape(z, c, options) < 0.0 ? stays : escapes) = true;
        }
      }
      on_boundary += escapes && stays;
    }
    EXPECT_GE(on_boundary, checked * 98 / 100) << on_boundary << " of " << checked;
  }
}

TEST(JuliaModifiedInverseIteration, CoversThePixelsOfTheSetEvenly) {
  // c = 0: the unit circle, which crosses about 2 pi / pixel size pixels.
  const PlaneView view{{0, 0}, 3.0, 300, 300};
  const auto points = julia_modified_inverse_iteration({0, 0}, view, 3);
  const auto density = point_density(points, view);
  int covered = 0;
  for (float d : density.values) covered += d > 0.0f;
  const double crossed = 2.0 * 3.141592653589793 / view.pixel_size();
  EXPECT_GT(covered, 0.95 * crossed);
  EXPECT_LT(covered, 1.6 * crossed);
  for (const auto& z : points) EXPECT_NEAR(glm::length(z), 1.0, 1e-12);
  EXPECT_LE(points.size(), std::size_t(3 * covered) + 3 * 300);
}

TEST(PointDensity, CountsPointsPerPixel) {
  const PlaneView view{{0.5, 0.5}, 1.0, 2, 2};
  const std::vector<glm::dvec2> points{{0.25, 0.75}, {0.25, 0.75}, {0.75, 0.25}, {5, 5}};
  const auto density = point_density(points, view);
  EXPECT_FLOAT_EQ(density.at(0, 0), 1.0f);  // two points: the most
  EXPECT_FLOAT_EQ(density.at(1, 1), float(std::log1p(1.0) / std::log1p(2.0)));
  EXPECT_FLOAT_EQ(density.at(1, 0), 0.0f);
}

}  // namespace
}  // namespace sightline::fractals
