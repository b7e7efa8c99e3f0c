#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace sightline::fractals {

// One map of an iterated function system, w(p) = (a x + b y + e, c x + d y + f),
// chosen with `probability` in the random iteration (Barnsley's notation).
struct AffineMap {
  double a, b, c, d, e, f;
  double probability;

  glm::dvec2 operator()(glm::dvec2 p) const {
    return {a * p.x + b * p.y + e, c * p.x + d * p.y + f};
  }
};

// An iterated function system: its attractor A is the one compact set with
// A = w_1(A) u ... u w_m(A).
struct Ifs {
  std::vector<AffineMap> maps;
};

// Barnsley's fern (Barnsley, "Fractals Everywhere", 1988): four maps, with the
// probabilities 0.01, 0.85, 0.07, 0.07.
Ifs barnsley_fern();

// The Sierpinski gasket as an IFS: three maps p -> p / 2 + t_k, equally likely,
// on the triangle (0, 0), (1, 0), (1/2, sqrt(3)/2).
Ifs sierpinski_ifs();

// Throws core::InputError naming the map when a coefficient is not finite, a
// probability is negative, the probabilities sum to 0, or a map is not a
// contraction (its largest singular value must be below 1); no maps at all is
// an error too.
void check_ifs(const Ifs& ifs);

// Deterministic rendering: P_0 = {start}, P_{k+1} = w_1(P_k) u ... u w_m(P_k),
// m^depth points after `depth` levels (iterate()). Throws as check_ifs does,
// and when m^depth exceeds kMaxIfsPoints.
std::vector<glm::dvec2> ifs_deterministic(const Ifs& ifs, int depth, glm::dvec2 start = {0, 0});

// Random iteration (the chaos game): p_{k+1} = w_i(p_k) with w_i chosen with its
// probability by counter_hash(seed, k); the first 64 points, still on their way to
// the attractor, are dropped. Returns `points` points. Throws as check_ifs
// does, and for a count outside 1..kMaxIfsPoints.
std::vector<glm::dvec2> ifs_random(const Ifs& ifs, std::size_t points, std::uint64_t seed = 1);

constexpr std::size_t kMaxIfsPoints = 200'000'000;

// The corners of the smallest axis-aligned box holding the points.
std::pair<glm::dvec2, glm::dvec2> bounding_box(std::span<const glm::dvec2> points);

}  // namespace sightline::fractals
