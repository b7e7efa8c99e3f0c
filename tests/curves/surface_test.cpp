#include <random>

#include <gtest/gtest.h>

#include "curves/bernstein.h"
#include "curves/bezier_patch.h"
#include "curves/bspline_surface.h"
#include "curves/cox_de_boor.h"
#include "curves/extrusion.h"
#include "curves/revolution.h"
#include "random_curves.h"

namespace sightline::curves {
namespace {

// The tensor-product Bernstein sum, evaluated directly.
glm::dvec3 bernstein_sum(const BezierPatch& patch, double u, double v) {
  glm::dvec3 numerator(0.0);
  double denominator = 0.0;
  const int m = patch.degree_u(), n = patch.degree_v();
  for (int i = 0; i <= m; ++i) {
    for (int j = 0; j <= n; ++j) {
      const double w = patch.is_rational() ? patch.weights()[i * (n + 1) + j] : 1.0;
      const double b = bernstein(i, m, u) * bernstein(j, n, v) * w;
      numerator += b * patch.point(i, j);
      denominator += b;
    }
  }
  return numerator / denominator;
}

BezierPatch random_patch(std::mt19937_64& rng, int m, int n, bool rational) {
  const int count = (m + 1) * (n + 1);
  return BezierPatch(m, n, test::random_points<3>(rng, count),
                     rational ? test::random_weights(rng, count) : std::vector<double>{});
}

TEST(BezierPatch, DeCasteljauInBothDirectionsEqualsTheBernsteinSum) {
  std::mt19937_64 rng(81);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    SCOPED_TRACE(trial);
    const auto patch = random_patch(rng, 1 + trial % 5, 1 + trial % 4, trial % 3 == 0);
    const double u = uniform(rng), v = uniform(rng);
    EXPECT_LT(glm::length(patch.evaluate(u, v) - bernstein_sum(patch, u, v)), 1e-11);
  }
}

TEST(BezierPatch, PartialsAndNormalMatchFiniteDifferences) {
  std::mt19937_64 rng(82);
  std::uniform_real_distribution<double> uniform(0.1, 0.9);
  for (int trial = 0; trial < 100; ++trial) {
    SCOPED_TRACE(trial);
    const auto patch = random_patch(rng, 2 + trial % 3, 2 + trial % 4, trial % 2 == 0);
    const double u = uniform(rng), v = uniform(rng), h = 1e-6;
    const auto d = patch.derivatives(u, v);
    const glm::dvec3 su = (patch.evaluate(u + h, v) - patch.evaluate(u - h, v)) / (2 * h);
    const glm::dvec3 sv = (patch.evaluate(u, v + h) - patch.evaluate(u, v - h)) / (2 * h);
    EXPECT_LT(glm::length(d.du - su), 1e-5 * std::max(1.0, glm::length(su)));
    EXPECT_LT(glm::length(d.dv - sv), 1e-5 * std::max(1.0, glm::length(sv)));
    const glm::dvec3 n = glm::normalize(glm::cross(su, sv));
    EXPECT_GT(glm::dot(patch.normal(u, v), n), 1.0 - 1e-6);
  }
}

TEST(BezierPatch, IsoCurvesLieOnTheSurface) {
  std::mt19937_64 rng(83);
  const auto patch = random_patch(rng, 3, 2, true);
  const auto along_v = patch.iso_u(0.3);
  const auto along_u = patch.iso_v(0.7);
  for (double t : {0.0, 0.4, 1.0}) {
    EXPECT_LT(glm::length(along_v.evaluate(t) - patch.evaluate(0.3, t)), 1e-12);
    EXPECT_LT(glm::length(along_u.evaluate(t) - patch.evaluate(t, 0.7)), 1e-12);
  }
}

TEST(BezierPatch, NormalAtACollapsedEdgeIsTheLimitFromInside) {
  // A cone-like patch whose u = 0 edge is one point (the apex at the origin).
  std::vector<glm::dvec3> points;
  for (int i = 0; i <= 1; ++i) {
    for (int j = 0; j <= 2; ++j) {
      points.push_back(i == 0 ? glm::dvec3(0, 0, 1) : glm::dvec3(j - 1.0, 1.0, 0.0));
    }
  }
  const BezierPatch patch(1, 2, points);
  const glm::dvec3 n = patch.normal(0.0, 0.5);
  EXPECT_NEAR(glm::length(n), 1.0, 1e-12);
  EXPECT_GT(glm::dot(n, patch.normal(0.01, 0.5)), 0.999);
}

TEST(BSplineSurface, EqualsTheTensorCoxDeBoorSum) {
  std::mt19937_64 rng(84);
  for (int trial = 0; trial < 60; ++trial) {
    SCOPED_TRACE(trial);
    const int du = 2 + trial % 3, dv = 2 + trial % 4;
    const int cu = du + trial % 4, cv = dv + trial % 3;
    const KnotVector ku = trial % 2
                              ? KnotVector::periodic(cu, du)
                              : KnotVector::nonuniform(test::random_knots(rng, cu, du), cu, du);
    const KnotVector kv = KnotVector::open(cv, dv);
    const bool rational = trial % 3 == 0;
    const BSplineSurface s(ku, kv, test::random_points<3>(rng, cu * cv),
                           rational ? test::random_weights(rng, cu * cv) : std::vector<double>{});
    std::uniform_real_distribution<double> uu(ku.domain().first, ku.domain().second);
    std::uniform_real_distribution<double> vv(kv.domain().first, kv.domain().second);
    const double u = uu(rng), v = vv(rng);
    const auto bu = cox_de_boor(ku, u), bv = cox_de_boor(kv, v);
    glm::dvec3 numerator(0.0);
    double denominator = 0.0;
    for (int i = 0; i < cu; ++i) {
      for (int j = 0; j < cv; ++j) {
        const double w = rational ? s.weights()[i * cv + j] : 1.0;
        const double b = bu[du - 1][i] * bv[dv - 1][j] * w;
        numerator += b * s.points()[i * cv + j];
        denominator += b;
      }
    }
    EXPECT_LT(glm::length(s.evaluate(u, v) - numerator / denominator), 1e-11);
    EXPECT_LT(glm::length(s.derivatives(u, v).point - s.evaluate(u, v)), 1e-11);
    EXPECT_LT(glm::length(s.iso_u(u).evaluate(v) - s.evaluate(u, v)), 1e-11);
    EXPECT_LT(glm::length(s.iso_v(v).evaluate(u) - s.evaluate(u, v)), 1e-11);
  }
}

BSplineCurve3 semicircle() {
  const double s = std::sqrt(0.5);
  // From the south pole to the north pole through (1, 0, 0), in the x-z plane.
  return BSplineCurve3({{0, 0, -1}, {1, 0, -1}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}},
                       KnotVector::nonuniform({0, 0, 0, 1, 1, 2, 2, 2}, 5, 3), {1, s, 1, s, 1});
}

TEST(Revolution, RevolvedSemicircleIsAnExactSphereWithOutwardNormals) {
  const auto sphere = revolve(semicircle(), glm::dvec3(0.0), glm::dvec3(0, 0, 1));
  for (int i = 0; i <= 20; ++i) {
    for (int j = 1; j < 20; ++j) {
      const double u = i / 20.0, v = 2.0 * j / 20.0;
      const glm::dvec3 p = sphere.evaluate(u, v);
      EXPECT_NEAR(glm::length(p), 1.0, 1e-14);
      EXPECT_GT(glm::dot(sphere.normal(u, v), p), 1.0 - 1e-9);  // outward
    }
  }
  // The poles: the normal is the limit from inside.
  EXPECT_LT(sphere.normal(0.3, 0.0).z, -0.99);
  EXPECT_GT(sphere.normal(0.3, 2.0).z, 0.99);
}

TEST(Revolution, AboutATiltedAxisKeepsDistancesToTheAxis) {
  const BSplineCurve3 line({{2, 0, 0}, {2, 0, 1}}, KnotVector::open(2, 2));
  const glm::dvec3 origin(1, 1, 1), axis(1, 2, 2);
  const auto surface = revolve(line, origin, axis);
  const glm::dvec3 z = glm::normalize(axis);
  const auto distance = [&](const glm::dvec3& p) {
    const glm::dvec3 d = p - origin;
    return glm::length(d - glm::dot(d, z) * z);
  };
  for (double u : {0.0, 0.13, 0.5, 0.77}) {
    for (double v : {0.0, 0.5, 1.0}) {
      EXPECT_NEAR(distance(surface.evaluate(u, v)), distance(line.evaluate(v)), 1e-12);
      EXPECT_NEAR(glm::dot(surface.evaluate(u, v) - origin, z),
                  glm::dot(line.evaluate(v) - origin, z), 1e-12);
    }
  }
}

TEST(Extrusion, TranslatesTheCurve) {
  const BSplineCurve3 curve({{0, 0, 0}, {1, 2, 0}, {3, 1, 0}, {4, 0, 0}}, KnotVector::open(4, 3));
  const glm::dvec3 d(0, 0, 2);
  const auto s = extrude(curve, d);
  for (double u : {0.0, 0.7, 1.5, 2.0}) {
    EXPECT_LT(glm::length(s.evaluate(u, 0.0) - curve.evaluate(u)), 1e-14);
    EXPECT_LT(glm::length(s.evaluate(u, 0.5) - (curve.evaluate(u) + 0.5 * d)), 1e-14);
    const glm::dvec3 expected = glm::normalize(glm::cross(curve.derivatives(u, 1)[1], d));
    EXPECT_GT(glm::dot(s.normal(u, 0.3), expected), 1.0 - 1e-12);
  }
}

}  // namespace
}  // namespace sightline::curves
