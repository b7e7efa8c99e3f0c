#pragma once

#include <cmath>
#include <span>
#include <string>

#include <glm/glm.hpp>

#include "core/input_error.h"

namespace sightline::curves {

// Checks a control polygon and its weights: at least `minimum` points, every
// coordinate finite, and either no weights (a polynomial curve) or exactly one
// finite positive weight per point. Throws core::InputError naming the field
// ("points[3][1] = nan is not finite", "weights[2] = -1 is not positive").
template <glm::length_t N>
void check_control_points(std::span<const glm::vec<N, double>> points,
                          std::span<const double> weights, std::size_t minimum) {
  if (points.size() < minimum) {
    throw core::InputError("points: " + std::to_string(points.size()) +
                           " control points given; at least " + std::to_string(minimum) +
                           " are needed");
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (glm::length_t c = 0; c < N; ++c) {
      if (!std::isfinite(points[i][c])) {
        throw core::InputError("points[" + std::to_string(i) + "][" + std::to_string(c) +
                               "] = " + core::format_number(points[i][c]) + " is not finite");
      }
    }
  }
  if (weights.empty()) return;
  if (weights.size() != points.size()) {
    throw core::InputError("weights: " + std::to_string(weights.size()) + " weights for " +
                           std::to_string(points.size()) +
                           " control points; give one weight per point");
  }
  for (std::size_t i = 0; i < weights.size(); ++i) {
    if (!std::isfinite(weights[i]) || !(weights[i] > 0.0)) {
      throw core::InputError("weights[" + std::to_string(i) +
                             "] = " + core::format_number(weights[i]) +
                             " is not a finite positive number; weights must be positive");
    }
  }
}

}  // namespace sightline::curves
