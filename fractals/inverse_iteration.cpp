// Julia sets by inverse iteration (Peitgen and Saupe, "The Science of Fractal
// Images", 1988, algorithm JuliaIIM):
//   1. the repelling fixed point, which lies on the Julia set;
//   2. repeated preimages z -> +-sqrt(z - c), the sign at random.
#include "fractals/inverse_iteration.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "curves/input_error.h"
#include "fractals/counter_hash.h"

namespace sightline::fractals {

glm::dvec2 complex_sqrt(glm::dvec2 w) {
  const double modulus = std::sqrt(w.x * w.x + w.y * w.y);
  const double re = std::sqrt(0.5 * (modulus + w.x));
  const double im = std::sqrt(std::max(0.0, 0.5 * (modulus - w.x)));
  return {re, w.y < 0.0 ? -im : im};
}

std::vector<glm::dvec2> julia_inverse_iteration(glm::dvec2 c,
                                                const InverseIterationOptions& options) {
  if (!std::isfinite(c.x) || !std::isfinite(c.y) || std::abs(c.x) > 1e6 || std::abs(c.y) > 1e6) {
    throw curves::InputError("Julia parameter c = " + curves::format_number(c.x) + "," +
                             curves::format_number(c.y) + " must be finite (within +-1e6)");
  }
  if (options.points < 1 || options.points > kMaxInversePoints) {
    throw curves::InputError("points " + std::to_string(options.points) +
                             " must be within 1..100000000");
  }
  // 1. The fixed points z = 1/2 +- sqrt(1/4 - c); the repelling one has |2z| >= 1.
  const glm::dvec2 root = complex_sqrt({0.25 - c.x, -c.y});
  glm::dvec2 z = glm::dvec2(0.5, 0.0) + root;
  if (glm::length(2.0 * z) < 1.0) z = glm::dvec2(0.5, 0.0) - root;
  // 2. Backward orbit.
  std::vector<glm::dvec2> points;
  points.reserve(options.points);
  for (std::size_t k = 0; k < options.points; ++k) {
    z = complex_sqrt(z - c);
    if (counter_hash(options.seed, k) >> 63) z = -z;
    points.push_back(z);
  }
  return points;
}

}  // namespace sightline::fractals
