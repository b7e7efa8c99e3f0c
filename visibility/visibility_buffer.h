#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/big_vector.h"
#include "core/input_error.h"

namespace sightline::visibility {

// The answer of a hidden-surface solver: for every pixel, the triangle of the
// projected scene seen at its centre (-1 for none) and its depth there (in the
// perspective-normalized space of the view, growing away from the eye;
// +infinity where nothing is seen). Row by row from the top, as images are.
struct VisibilityBuffer {
  int width = 0, height = 0;
  core::BigVector<std::int32_t> triangle;
  core::BigVector<double> depth;

  VisibilityBuffer() = default;
  VisibilityBuffer(int width_, int height_)
      : width(width_),
        height(height_),
        triangle(std::size_t(width_) * std::size_t(height_), -1),
        depth(std::size_t(width_) * std::size_t(height_), std::numeric_limits<double>::infinity()) {
  }

  std::size_t index(int x, int y) const { return std::size_t(y) * std::size_t(width) + x; }
};

// The work a solver did, as named counts (depth tests, splits, windows,
// rays, nodes visited, ...) in the order the solver reports them, and the time
// it spent building a structure that could be reused across views (a BSP
// tree, a bounding volume hierarchy), which is not part of its solving time.
struct SolverStats {
  std::vector<std::pair<std::string, std::uint64_t>> work;
  double build_ms = 0.0;

  // Adds `amount` to the count named `key` (made on first use).
  void add(const std::string& key, std::uint64_t amount) {
    for (auto& [name, value] : work)
      if (name == key) {
        value += amount;
        return;
      }
    work.emplace_back(key, amount);
  }
  std::uint64_t get(const std::string& key) const {
    for (const auto& [name, value] : work)
      if (name == key) return value;
    return 0;
  }
};

// The most work an object-space solver may do (pair tests, clips, polygons
// made by splitting) before it gives up: depth sort, BSP trees and
// Weiler-Atherton are quadratic in the worst case, and a large scene must get
// a clear answer in seconds rather than a run of hours or an exhausted memory.
inline constexpr std::uint64_t kMaxSolverWork = 2'000'000'000;

// The most polygons splitting may add for n triangles (depth sort, BSP tree).
inline constexpr std::uint64_t max_solver_splits(std::size_t n) {
  return 8 * std::uint64_t{n} + 1'000'000;
}

// Throws core::InputError when `done` exceeds `limit`: "SOLVER: more than
// LIMIT WHAT for N triangles; ...".
inline void check_solver_work(std::string_view solver, std::uint64_t done, std::uint64_t limit,
                              std::string_view what, std::size_t triangles) {
  if (done <= limit) return;
  throw core::InputError(std::string(solver) + ": more than " + std::to_string(limit) + " " +
                         std::string(what) + " for " + std::to_string(triangles) +
                         " triangles; this solver is quadratic in the worst case: use zbuffer, "
                         "scanline, warnock or raycast for a scene this large");
}

}  // namespace sightline::visibility
