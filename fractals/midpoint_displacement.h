#pragma once

#include <cstdint>

#include "meshing/raster.h"

namespace sightline::fractals {

// The statistics of fractional Brownian terrain over the square [-1, 1]^2:
// the variogram E[(z(p) - z(q))^2] = sigma^2 (|p - q| / 2)^(2H). The Hurst
// exponent H in (0, 1) sets the roughness (small H rough, large H smooth);
// sigma is the standard deviation of the height difference across the whole
// square. The same seed gives bit-identical heights everywhere.
struct FbmOptions {
  double hurst = 0.8;
  double sigma = 0.5;
  std::uint64_t seed = 1;
};

// Throws core::InputError unless 0 < hurst < 1 and sigma is finite and
// positive.
void check_fbm_options(const FbmOptions& options);

// The largest `levels` diamond_square accepts: 2^14 + 1 = 16385 samples a side.
constexpr int kMaxDiamondSquareLevels = 14;

// Fractional Brownian terrain by midpoint displacement on a (2^levels + 1)^2
// grid, the diamond-square scheme of Fournier, Fussell and Carpenter (1982):
// 1. the four corners get independent heights of variance sigma^2 / 2;
// 2. per level, with squares of side s: (diamond) each square's centre gets the
//    mean of its four corners, (square) each edge midpoint the mean of its
//    four (three at the border) neighbours, and every new point a random
//    displacement of variance sigma^2 l^(2H) (1 - 2^(H-2) - 2^(2H-3)), l the
//    distance to those neighbours as a fraction of the side: the variance of
//    an fBm point about the mean of four neighbours on a square around it, so
//    that the variogram grows as lag^(2H).
// Returns a one-channel raster of heights (row 0 at y = +1), computed in double
// precision. Each displacement is counter_hash(seed, x, y): the result does not
// depend on the number of threads. Throws core::InputError for levels
// outside 1..kMaxDiamondSquareLevels and as check_fbm_options does.
meshing::Raster diamond_square(int levels, const FbmOptions& options = {});

}  // namespace sightline::fractals
