// Iterated function systems (Hutchinson, "Fractals and self-similarity", 1981;
// Barnsley, "Fractals Everywhere", 1988):
//   deterministic: 1. apply every map to every point, level by level;
//   random: 2. cumulative probabilities, 3. the chaos game.
#include "fractals/ifs.h"

#include <cmath>
#include <limits>
#include <string>

#include "core/input_error.h"
#include "core/progress.h"
#include "fractals/counter_hash.h"
#include "fractals/iterate.h"

namespace sightline::fractals {

Ifs barnsley_fern() {
  return {{{0.0, 0.0, 0.0, 0.16, 0.0, 0.0, 0.01},
           {0.85, 0.04, -0.04, 0.85, 0.0, 1.6, 0.85},
           {0.2, -0.26, 0.23, 0.22, 0.0, 1.6, 0.07},
           {-0.15, 0.28, 0.26, 0.24, 0.0, 0.44, 0.07}}};
}

Ifs sierpinski_ifs() {
  const double h = std::sqrt(3.0) / 4.0;
  return {{{0.5, 0, 0, 0.5, 0.0, 0.0, 1.0 / 3.0},
           {0.5, 0, 0, 0.5, 0.5, 0.0, 1.0 / 3.0},
           {0.5, 0, 0, 0.5, 0.25, h, 1.0 / 3.0}}};
}

void check_ifs(const Ifs& ifs) {
  using core::format_number;
  if (ifs.maps.empty()) throw core::InputError("an IFS needs at least one map");
  double total = 0.0;
  for (std::size_t k = 0; k < ifs.maps.size(); ++k) {
    const AffineMap& w = ifs.maps[k];
    const std::string name = "IFS map " + std::to_string(k + 1);
    for (double v : {w.a, w.b, w.c, w.d, w.e, w.f, w.probability}) {
      if (!std::isfinite(v) || std::abs(v) > 1e9) {
        throw core::InputError(name + ": coefficient " + core::format_number(v) +
                               " must be finite (within +-1e9)");
      }
    }
    if (w.probability < 0.0) {
      throw core::InputError(name + ": probability " + core::format_number(w.probability) +
                             " is negative");
    }
    // The largest singular value of [[a, b], [c, d]].
    const double s = w.a * w.a + w.b * w.b + w.c * w.c + w.d * w.d;
    const double det = w.a * w.d - w.b * w.c;
    const double sigma = std::sqrt(0.5 * (s + std::sqrt(std::max(0.0, s * s - 4.0 * det * det))));
    if (!(sigma < 1.0)) {
      throw core::InputError(name + ": not a contraction (it stretches by " +
                             core::format_number(sigma) + "; every map must shrink distances)");
    }
    total += w.probability;
  }
  if (!(total > 0.0)) throw core::InputError("the IFS probabilities sum to 0");
}

std::vector<glm::dvec2> ifs_deterministic(const Ifs& ifs, int depth, glm::dvec2 start) {
  check_ifs(ifs);
  const double count = std::pow(double(ifs.maps.size()), double(std::max(depth, 0)));
  if (depth < 0 || count > double(kMaxIfsPoints)) {
    throw core::InputError("IFS depth " + std::to_string(depth) + " with " +
                           std::to_string(ifs.maps.size()) + " maps gives " +
                           core::format_number(count) + " points; the limit is " +
                           std::to_string(kMaxIfsPoints));
  }
  // 1. P_{k+1} = union of w_i(P_k).
  return iterate(std::vector<glm::dvec2>{start}, depth, [&](std::vector<glm::dvec2> level, int) {
    std::vector<glm::dvec2> next;
    next.reserve(level.size() * ifs.maps.size());
    for (const AffineMap& w : ifs.maps)
      for (const glm::dvec2& p : level) next.push_back(w(p));
    return next;
  });
}

std::vector<glm::dvec2> ifs_random(const Ifs& ifs, std::size_t points, std::uint64_t seed) {
  check_ifs(ifs);
  if (points < 1 || points > kMaxIfsPoints) {
    throw core::InputError("IFS points " + std::to_string(points) + " must be within 1.." +
                           std::to_string(kMaxIfsPoints));
  }
  // 2. Cumulative probabilities.
  std::vector<double> cumulative;
  double total = 0.0;
  for (const AffineMap& w : ifs.maps) cumulative.push_back(total += w.probability);
  // 3. The chaos game from the origin; the transient is dropped.
  constexpr std::size_t kTransient = 64;
  std::vector<glm::dvec2> result;
  result.reserve(points);
  glm::dvec2 p{0.0, 0.0};
  constexpr std::size_t kReportEvery = std::size_t{1} << 20;
  core::ProgressTask progress("chaos game", static_cast<double>(points + kTransient));
  for (std::size_t k = 0; k < points + kTransient; ++k) {
    if (k % kReportEvery == kReportEvery - 1) progress.advance(kReportEvery);
    const double u = unit_interval(counter_hash(seed, k)) * total;
    std::size_t i = 0;
    while (i + 1 < cumulative.size() && !(u < cumulative[i])) ++i;
    p = ifs.maps[i](p);
    if (k >= kTransient) result.push_back(p);
  }
  return result;
}

std::pair<glm::dvec2, glm::dvec2> bounding_box(std::span<const glm::dvec2> points) {
  glm::dvec2 lo(std::numeric_limits<double>::infinity()), hi(-lo);
  for (const glm::dvec2& p : points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  return {lo, hi};
}

}  // namespace sightline::fractals
