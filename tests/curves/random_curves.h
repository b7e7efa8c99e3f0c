#pragma once

#include <random>
#include <vector>

#include <glm/glm.hpp>

#include "curves/bspline_curve.h"

namespace sightline::test {

// Random inputs for property tests, from a fixed seed per case.
template <glm::length_t N>
std::vector<glm::vec<N, double>> random_points(std::mt19937_64& rng, int count,
                                               double scale = 10.0) {
  std::uniform_real_distribution<double> coordinate(-scale, scale);
  std::vector<glm::vec<N, double>> points(count);
  for (auto& p : points) {
    for (glm::length_t c = 0; c < N; ++c) p[c] = coordinate(rng);
  }
  return points;
}

inline std::vector<double> random_weights(std::mt19937_64& rng, int count) {
  std::uniform_real_distribution<double> weight(0.25, 4.0);
  std::vector<double> weights(count);
  for (auto& w : weights) w = weight(rng);
  return weights;
}

// Non-decreasing knots with multiplicity below the order and clamped ends.
inline std::vector<double> random_knots(std::mt19937_64& rng, int count, int order) {
  std::uniform_int_distribution<int> step(0, 3);
  std::vector<double> knots;
  for (int j = 0; j < order; ++j) knots.push_back(0.0);
  double u = 0.0;
  int run = order;  // the first interior knot never repeats 0
  while (static_cast<int>(knots.size()) < count) {
    const int s = step(rng);
    if (s == 0 && run + 1 < order - 1) {
      ++run;
    } else {
      u += 0.25 * (s + 1);
      run = 0;
    }
    knots.push_back(u);
  }
  u += 1.0;
  for (int j = 0; j < order; ++j) knots.push_back(u);
  return knots;
}

// A random B-spline of order `order` with `count` control points, rational
// if asked; knots clamped (open) or random non-uniform.
template <glm::length_t N>
curves::BSplineCurve<N> random_bspline(std::mt19937_64& rng, int count, int order, bool rational,
                                       bool nonuniform) {
  auto points = random_points<N>(rng, count);
  auto weights = rational ? random_weights(rng, count) : std::vector<double>{};
  auto knots = nonuniform
                   ? curves::KnotVector::nonuniform(random_knots(rng, count, order), count, order)
                   : curves::KnotVector::open(count, order);
  return curves::BSplineCurve<N>(points, knots, weights);
}

}  // namespace sightline::test
