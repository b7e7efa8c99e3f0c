#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "fractals/plane_view.h"

namespace sightline::fractals {

struct InverseIterationOptions {
  std::size_t points = 200000;  // 1..10^8
  std::uint64_t seed = 1;
};

// The largest point count of julia_inverse_iteration.
constexpr std::size_t kMaxInversePoints = 100'000'000;

// The Julia set of z -> z^2 + c by inverse iteration (the inverse side of the
// invariant fractal, P_{k+1} = F^{-1}(P_k)): starting from the repelling fixed
// point z* = 1/2 + sqrt(1/4 - c) (which lies on the Julia set), each step takes
// one of the two preimages +-sqrt(z - c), the sign by counter_hash(seed, k).
// The Julia set repels forward orbits and so attracts these backward ones:
// every point lies on the set, to rounding. Returns `points` points (complex
// numbers as (real, imaginary)). Throws core::InputError for a c that is not
// finite or a count outside 1..kMaxInversePoints.
std::vector<glm::dvec2> julia_inverse_iteration(glm::dvec2 c,
                                                const InverseIterationOptions& options = {});

// The modified inverse iteration (Peitgen and Saupe 1988, MIIM): a depth-first
// walk of the tree of preimages from the repelling fixed point, a branch cut
// off once its point falls in a pixel of `view` already hit `hits_per_pixel`
// times (or outside the view after `hits_per_pixel` steps outside). Covers the
// Julia set evenly where random inverse iteration crowds a few parts; at most
// `max_points` points. Throws core::InputError as julia_inverse_iteration
// does and for a bad view or a hits_per_pixel outside 1..1000.
std::vector<glm::dvec2> julia_modified_inverse_iteration(glm::dvec2 c, const PlaneView& view,
                                                         int hits_per_pixel = 4,
                                                         std::size_t max_points = 50'000'000);

// The principal square root of a complex number (real part >= 0).
glm::dvec2 complex_sqrt(glm::dvec2 w);

}  // namespace sightline::fractals
