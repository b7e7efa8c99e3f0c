// Haloed lines (Appel, Rohlf and Stein 1979).
//  1. Index the pieces' image boxes in a grid.
//  2. For each piece, find the pieces that cross it properly (exact side tests
//     at both ends of both) and that lie nearer at the crossing.
//  3. Cut a gap of halo / sin(angle) on each side of every such crossing and
//     keep what remains.
#include "visibility/haloed_lines.h"

#include <algorithm>
#include <cmath>

#include "visibility/image_grid.h"
#include "visibility/predicates.h"

namespace sightline::visibility {

namespace {

double cross(const glm::dvec2& u, const glm::dvec2& v) {
  return u.x * v.y - u.y * v.x;
}

}  // namespace

std::vector<LinePiece> haloed_lines(std::span<const LinePiece> pieces, double halo) {
  if (!(halo > 0.0)) return {pieces.begin(), pieces.end()};
  // 1. The grid.
  std::vector<Box2> boxes(pieces.size());
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    boxes[i].add(pieces[i].a);
    boxes[i].add(pieces[i].b);
  }
  const ImageGrid grid(boxes, pieces.size());
  std::vector<LinePiece> out;
  std::vector<std::pair<double, double>> gaps;
  std::vector<std::uint32_t> seen(pieces.size(), 0);
  std::uint32_t round = 0;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const LinePiece& p = pieces[i];
    const glm::dvec2 d = p.b - p.a;
    const double length = glm::length(d);
    gaps.clear();
    ++round;
    // 2. The pieces in front that cross it.
    grid.for_each_near_segment(p.a, p.b, [&](std::uint32_t j) {
      if (j == i || seen[j] == round) return;
      seen[j] = round;
      const LinePiece& q = pieces[j];
      const int sa = orient2d(q.a, q.b, p.a), sb = orient2d(q.a, q.b, p.b);
      const int qa = orient2d(p.a, p.b, q.a), qb = orient2d(p.a, p.b, q.b);
      if (sa * sb >= 0 || qa * qb >= 0) return;  // no proper crossing
      const glm::dvec2 e = q.b - q.a;
      const double t = cross(q.a - p.a, e) / cross(d, e);
      const double u = cross(q.a - p.a, d) / cross(d, e);
      const double depth_p = p.depth_a + t * (p.depth_b - p.depth_a);
      const double depth_q = q.depth_a + u * (q.depth_b - q.depth_a);
      if (depth_p - depth_q <= ProjectedScene::depth_tolerance(depth_p)) return;  // p in front
      // 3. The gap: within `halo` of q's line, measured across q.
      const double sine = std::abs(cross(d, e)) / (length * glm::length(e));
      const double half = std::min(halo / std::max(sine, 1e-12), 8.0 * halo) / length;
      gaps.push_back({t - half, t + half});
    });
    if (gaps.empty()) {
      out.push_back(p);
      continue;
    }
    std::sort(gaps.begin(), gaps.end());
    double t = 0.0;
    auto keep = [&](double t0, double t1) {
      if (t1 <= t0) return;
      out.push_back({p.a + t0 * d, p.a + t1 * d, p.kind, p.depth_a + t0 * (p.depth_b - p.depth_a),
                     p.depth_a + t1 * (p.depth_b - p.depth_a), p.layer});
    };
    for (const auto& [lo, hi] : gaps) {
      if (lo > t) keep(t, std::min(lo, 1.0));
      t = std::max(t, hi);
      if (t >= 1.0) break;
    }
    if (t < 1.0) keep(t, 1.0);
  }
  return out;
}

}  // namespace sightline::visibility
