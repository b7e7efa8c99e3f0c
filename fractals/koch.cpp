// The Koch curve and snowflake (von Koch 1904): P_{k+1} = F(P_k), F replacing
// each segment p q by p, p + (q-p)/3, the apex of the equilateral triangle on
// the middle third, p + 2(q-p)/3 (iterate()).
#include "fractals/koch.h"

#include <cmath>
#include <string>

#include "core/input_error.h"
#include "fractals/iterate.h"

namespace sightline::fractals {

namespace {

// One level on an open polyline; bumps to the left (side = +1) or right (-1).
std::vector<glm::dvec2> koch_step(const std::vector<glm::dvec2>& line, double side) {
  std::vector<glm::dvec2> next;
  next.reserve(4 * (line.size() - 1) + 1);
  const double apex = side * std::sqrt(3.0) / 6.0;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const glm::dvec2 p = line[i], d = line[i + 1] - line[i];
    next.push_back(p);
    next.push_back(p + d / 3.0);
    next.push_back(p + 0.5 * d + apex * glm::dvec2(-d.y, d.x));
    next.push_back(p + 2.0 * d / 3.0);
  }
  next.push_back(line.back());
  return next;
}

void check_depth(int depth) {
  if (depth < 0 || depth > kMaxKochDepth) {
    throw core::InputError("Koch depth " + std::to_string(depth) + " must be within 0.." +
                           std::to_string(kMaxKochDepth));
  }
}

}  // namespace

std::vector<glm::dvec2> koch_curve(int depth, glm::dvec2 a, glm::dvec2 b) {
  check_depth(depth);
  return iterate(std::vector<glm::dvec2>{a, b}, depth,
                 [](std::vector<glm::dvec2> line, int) { return koch_step(line, 1.0); });
}

std::vector<glm::dvec2> koch_snowflake(int depth) {
  check_depth(depth);
  // The triangle counter-clockwise, closed; outward is to the right of travel.
  std::vector<glm::dvec2> triangle{{0.0, 0.0}, {1.0, 0.0}, {0.5, std::sqrt(3.0) / 2.0}, {0.0, 0.0}};
  auto closed = iterate(std::move(triangle), depth,
                        [](std::vector<glm::dvec2> line, int) { return koch_step(line, -1.0); });
  closed.pop_back();
  return closed;
}

}  // namespace sightline::fractals
