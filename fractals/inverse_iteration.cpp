// Julia sets by inverse iteration (Peitgen and Saupe, "The Science of Fractal
// Images", 1988, algorithm JuliaIIM):
//   1. the repelling fixed point, which lies on the Julia set;
//   2. repeated preimages z -> +-sqrt(z - c), the sign at random;
//   3. (modified) every preimage, depth first, until each pixel has its hits.
#include "fractals/inverse_iteration.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/input_error.h"
#include "fractals/counter_hash.h"

namespace sightline::fractals {

glm::dvec2 complex_sqrt(glm::dvec2 w) {
  const double modulus = std::sqrt(w.x * w.x + w.y * w.y);
  const double re = std::sqrt(0.5 * (modulus + w.x));
  const double im = std::sqrt(std::max(0.0, 0.5 * (modulus - w.x)));
  return {re, w.y < 0.0 ? -im : im};
}

namespace {

void check_parameters(glm::dvec2 c, std::size_t points) {
  if (!std::isfinite(c.x) || !std::isfinite(c.y) || std::abs(c.x) > 1e6 || std::abs(c.y) > 1e6) {
    throw core::InputError("Julia parameter c = " + core::format_number(c.x) + "," +
                           core::format_number(c.y) + " must be finite (within +-1e6)");
  }
  if (points < 1 || points > kMaxInversePoints) {
    throw core::InputError("points " + std::to_string(points) + " must be within 1..100000000");
  }
}

// 1. The fixed points z = 1/2 +- sqrt(1/4 - c); the repelling one has |2z| >= 1.
glm::dvec2 repelling_fixed_point(glm::dvec2 c) {
  const glm::dvec2 root = complex_sqrt({0.25 - c.x, -c.y});
  const glm::dvec2 z = glm::dvec2(0.5, 0.0) + root;
  return glm::length(2.0 * z) < 1.0 ? glm::dvec2(0.5, 0.0) - root : z;
}

}  // namespace

std::vector<glm::dvec2> julia_inverse_iteration(glm::dvec2 c,
                                                const InverseIterationOptions& options) {
  check_parameters(c, options.points);
  glm::dvec2 z = repelling_fixed_point(c);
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

std::vector<glm::dvec2> julia_modified_inverse_iteration(glm::dvec2 c, const PlaneView& view,
                                                         int hits_per_pixel,
                                                         std::size_t max_points) {
  check_parameters(c, max_points);
  check_plane_view(view);
  if (hits_per_pixel < 1 || hits_per_pixel > 1000) {
    throw core::InputError("hits per pixel " + std::to_string(hits_per_pixel) +
                           " must be within 1..1000");
  }
  // 3. Depth first through the preimages, each point counted in its pixel.
  std::vector<std::uint16_t> hits(std::size_t(view.width) * view.height, 0);
  std::size_t outside = 0;
  std::vector<glm::dvec2> points, stack{repelling_fixed_point(c)};
  while (!stack.empty() && points.size() < max_points) {
    const glm::dvec2 z = stack.back();
    stack.pop_back();
    const glm::dvec2 q = view.to_image(z);
    if (q.x >= 0.0 && q.y >= 0.0 && q.x < view.width && q.y < view.height) {
      auto& count = hits[std::size_t(q.y) * view.width + std::size_t(q.x)];
      if (count >= hits_per_pixel) continue;
      ++count;
    } else if (++outside > std::size_t(hits_per_pixel) * view.width) {
      continue;
    }
    points.push_back(z);
    const glm::dvec2 w = complex_sqrt(z - c);
    stack.push_back(w);
    stack.push_back(-w);
  }
  return points;
}

}  // namespace sightline::fractals
