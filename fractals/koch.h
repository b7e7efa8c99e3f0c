#pragma once

#include <vector>

#include <glm/glm.hpp>

namespace sightline::fractals {

// The largest depth: 4^12 = 16.8M segments per side.
constexpr int kMaxKochDepth = 12;

// The Koch curve (von Koch 1904) from a to b at `depth`: every segment
// replaced by four of a third its length, the middle two forming an
// equilateral bump to the left of the direction of travel; 4^depth + 1
// points, length |b - a| (4/3)^depth. Throws core::InputError for a depth
// outside 0..kMaxKochDepth.
std::vector<glm::dvec2> koch_curve(int depth, glm::dvec2 a = {0, 0}, glm::dvec2 b = {1, 0});

// The Koch snowflake: the Koch curve on each side of the unit equilateral
// triangle (0, 0), (1, 0), (1/2, sqrt(3)/2), bumps outward; a closed
// counter-clockwise polygon of 3 * 4^depth points (the first not repeated),
// area (sqrt(3)/4) (8/5 - (3/5) (4/9)^depth).
std::vector<glm::dvec2> koch_snowflake(int depth);

}  // namespace sightline::fractals
