// Midpoint displacement (diamond-square): Fournier, Fussell and Carpenter,
// "Computer rendering of stochastic models", CACM 25(6), 1982; the fBm
// variances as in Voss, "Random fractal forgeries", 1985.
//   1. corners; per level 2. diamond step, 3. square step (steps marked below).
#include "fractals/midpoint_displacement.h"

#include <cmath>
#include <string>
#include <vector>

#include <tbb/parallel_for.h>

#include "core/big_vector.h"
#include "core/input_error.h"
#include "fractals/counter_hash.h"
#include "fractals/iterate.h"

namespace sightline::fractals {

void check_fbm_options(const FbmOptions& options) {
  using core::format_number;
  if (!(options.hurst > 0.0 && options.hurst < 1.0)) {
    throw core::InputError("Hurst exponent " + core::format_number(options.hurst) +
                           " must lie strictly between 0 and 1");
  }
  if (!(std::isfinite(options.sigma) && options.sigma > 0.0)) {
    throw core::InputError("height scale " + core::format_number(options.sigma) +
                           " must be finite and positive");
  }
}

meshing::Raster diamond_square(int levels, const FbmOptions& options) {
  if (levels < 1 || levels > kMaxDiamondSquareLevels) {
    throw core::InputError("diamond-square levels " + std::to_string(levels) +
                           " must be within 1.." + std::to_string(kMaxDiamondSquareLevels) +
                           " (2^levels + 1 samples a side)");
  }
  check_fbm_options(options);
  const int n = (1 << levels) + 1;
  const double side = n - 1;
  const double h = options.hurst;
  // Var(z(m) - mean of its four neighbours at distance d) for isotropic fBm with
  // variogram c r^(2H): the neighbours form a square of side d sqrt(2) and
  // diagonal 2d, so c d^(2H) (1 - 2^(H-2) - 2^(2H-3)).
  const double midpoint = std::sqrt(1.0 - std::pow(2.0, h - 2.0) - std::pow(2.0, 2.0 * h - 3.0));
  using Grid = core::BigVector<double>;
  auto at = [n](Grid& z, int x, int y) -> double& { return z[std::size_t(y) * n + x]; };
  // The displacement's standard deviation for parents `distance` samples away
  // (two std::pow per level; the hash and bell() are exact integer and
  // dyadic arithmetic).
  auto deviation = [&](double distance) {
    return options.sigma * std::pow(distance / side, h) * midpoint;
  };
  auto displacement = [&](int x, int y, double deviation_) {
    return deviation_ * bell(counter_hash(options.seed, std::uint64_t(x), std::uint64_t(y)));
  };
  // Rows y0, y0 + dy, ... in parallel; each point depends only on the level before.
  auto rows = [&](int y0, int dy, auto&& row) {
    const int count = (n - 1 - y0) / dy + 1;
    tbb::parallel_for(0, count, [&](int r) { row(y0 + r * dy); });
  };

  // 1. Corners: independent, so that opposite edges differ with variance sigma^2.
  Grid corners(std::size_t(n) * n, 0.0);
  for (int y : {0, n - 1})
    for (int x : {0, n - 1}) at(corners, x, y) = displacement(x, y, options.sigma * std::sqrt(0.5));

  // P_{k+1} = F(P_k): each level fills the centres and edge midpoints of its squares.
  const Grid z = iterate(std::move(corners), levels, [&](Grid g, int level) {
    const int s = (n - 1) >> level, half = s / 2;
    const double diagonal = deviation(half * std::sqrt(2.0)), straight = deviation(half);
    // 2. Diamond step: square centres from their four corners, at distance half * sqrt(2).
    rows(half, s, [&](int y) {
      for (int x = half; x < n; x += s) {
        at(g, x, y) = 0.25 * (at(g, x - half, y - half) + at(g, x + half, y - half) +
                              at(g, x - half, y + half) + at(g, x + half, y + half)) +
                      displacement(x, y, diagonal);
      }
    });
    // 3. Square step: edge midpoints from the centres and corners around them.
    rows(0, half, [&](int y) {
      for (int x = (y / half) % 2 == 0 ? half : 0; x < n; x += s) {
        double sum = 0.0;
        int count = 0;
        if (x >= half) sum += at(g, x - half, y), ++count;
        if (x + half < n) sum += at(g, x + half, y), ++count;
        if (y >= half) sum += at(g, x, y - half), ++count;
        if (y + half < n) sum += at(g, x, y + half), ++count;
        at(g, x, y) = sum / count + displacement(x, y, straight);
      }
    });
    return g;
  });

  meshing::Raster heights(n, n, 1);
  for (std::size_t i = 0; i < z.size(); ++i) heights.values[i] = float(z[i]);
  return heights;
}

}  // namespace sightline::fractals
