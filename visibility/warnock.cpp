// Warnock's area subdivision (Warnock, "A Hidden-Surface Algorithm for
// Computer Generated Half-Tone Pictures", 1969; Foley et al. 15.7.1). A
// window is the rectangle of the pixel centres it holds.
//   1. Classify each triangle of the parent's list against the window:
//      disjoint (dropped), surrounding (covers every centre), or
//      intersecting/contained (the rest).
//   2. No triangle left: the window shows the background.
//   3. One triangle, not surrounding: it is scan-converted within the window.
//   4. A surrounding triangle nearer than every other triangle's plane at the
//      window's four corners (planes are linear, so nearer throughout): the
//      window shows it.
//   5. A single pixel: the nearest triangle that covers its centre.
//   6. Otherwise the window is cut into four and each quarter goes to step 1.
#include "visibility/warnock.h"

#include <cmath>
#include <vector>

#include "core/progress.h"
#include "visibility/scan_convert.h"

namespace sightline::visibility {

namespace {

enum class Relation { disjoint, intersecting, surrounding };

struct Warnock {
  const ProjectedScene& scene;
  VisibilityBuffer& buffer;
  core::ProgressTask progress;  // pixels settled
  std::uint64_t windows = 0, subdivisions = 0, pixel_windows = 0, classifications = 0;

  // The triangle's relation to the centres [x0 + 1/2, x1 - 1/2] x [y0 + 1/2, y1 - 1/2].
  Relation classify(const ProjectedTriangle& t, const PixelRect& w) const {
    const double lo_x = w.x0 + 0.5, hi_x = w.x1 - 0.5, lo_y = w.y0 + 0.5, hi_y = w.y1 - 0.5;
    double min_x = t.p[0].x, max_x = min_x, min_y = t.p[0].y, max_y = min_y;
    for (int i = 1; i < 3; ++i) {
      min_x = std::min(min_x, t.p[i].x);
      max_x = std::max(max_x, t.p[i].x);
      min_y = std::min(min_y, t.p[i].y);
      max_y = std::max(max_y, t.p[i].y);
    }
    if (max_x < lo_x || min_x > hi_x || max_y < lo_y || min_y > hi_y) return Relation::disjoint;
    const glm::dvec2 corners[4] = {{lo_x, lo_y}, {hi_x, lo_y}, {hi_x, hi_y}, {lo_x, hi_y}};
    int inside_all = 0;
    for (int e = 0; e < 3; ++e) {
      const glm::dvec2 a(t.p[e]), b(t.p[(e + 1) % 3]);
      const glm::dvec2 ab = b - a;
      const double scale = 1e-9 * (std::abs(ab.x) + std::abs(ab.y)) *
                           (std::abs(hi_x - a.x) + std::abs(lo_x - a.x) + std::abs(hi_y - a.y) +
                            std::abs(lo_y - a.y) + 1.0);
      int outside = 0, inside = 0;
      for (const auto& q : corners) {
        const double f = ab.x * (q.y - a.y) - ab.y * (q.x - a.x);  // > 0: inside
        outside += f < -scale;
        inside += f > scale;
      }
      if (outside == 4) return Relation::disjoint;  // a separating edge
      inside_all += inside == 4;
    }
    return inside_all == 3 ? Relation::surrounding : Relation::intersecting;
  }

  void fill(const PixelRect& w, std::uint32_t k) {
    const ProjectedTriangle& t = scene.triangles[k];
    for (int y = w.y0; y < w.y1; ++y)
      for (int x = w.x0; x < w.x1; ++x) {
        buffer.triangle[buffer.index(x, y)] = static_cast<std::int32_t>(k);
        buffer.depth[buffer.index(x, y)] = t.depth_at({x + 0.5, y + 0.5});
      }
  }

  // Whether surrounder s is nearer than triangle k over the window (ties go
  // to the lower index, as in the z-buffer).
  bool in_front(std::uint32_t s, std::uint32_t k, const PixelRect& w) const {
    const ProjectedTriangle &a = scene.triangles[s], &b = scene.triangles[k];
    for (double y : {w.y0 + 0.5, w.y1 - 0.5})
      for (double x : {w.x0 + 0.5, w.x1 - 0.5}) {
        const double za = a.depth_at({x, y}), zb = b.depth_at({x, y});
        if (za > zb || (za == zb && k < s)) return false;
      }
    return true;
  }

  void subdivide(const PixelRect& w, const std::vector<std::uint32_t>& parent) {
    std::vector<std::uint32_t> list;
    if (settle(w, parent, list)) {
      progress.advance(double(w.x1 - w.x0) * double(w.y1 - w.y0));
      return;
    }
    // 6. Four quarters (two halves for a window one pixel wide or high).
    ++subdivisions;
    const int mx = w.x1 - w.x0 > 1 ? (w.x0 + w.x1) / 2 : w.x1;
    const int my = w.y1 - w.y0 > 1 ? (w.y0 + w.y1) / 2 : w.y1;
    for (const PixelRect& q : {PixelRect{w.x0, w.y0, mx, my}, PixelRect{mx, w.y0, w.x1, my},
                               PixelRect{w.x0, my, mx, w.y1}, PixelRect{mx, my, w.x1, w.y1}})
      if (!q.empty()) subdivide(q, list);
  }

  // Steps 1-5 for window w: true when they settle it, false when it must be
  // subdivided over `list`, the triangles that meet it.
  bool settle(const PixelRect& w, const std::vector<std::uint32_t>& parent,
              std::vector<std::uint32_t>& list) {
    ++windows;
    // 1. Classification.
    std::vector<std::uint32_t> surrounders;
    for (std::uint32_t k : parent) {
      ++classifications;
      const Relation r = classify(scene.triangles[k], w);
      if (r == Relation::disjoint) continue;
      list.push_back(k);
      if (r == Relation::surrounding) surrounders.push_back(k);
    }
    // 2. Empty.
    if (list.empty()) return true;
    // 3. One triangle.
    if (list.size() == 1 && surrounders.empty()) {
      const ProjectedTriangle& t = scene.triangles[list[0]];
      scan_convert_triangle(t.p[0], t.p[1], t.p[2], w, [&](int row, int x0, int x1) {
        for (int x = x0; x < x1; ++x) {
          buffer.triangle[buffer.index(x, row)] = static_cast<std::int32_t>(list[0]);
          buffer.depth[buffer.index(x, row)] = t.depth_at({x + 0.5, row + 0.5});
        }
      });
      return true;
    }
    // 4. A surrounder in front of everything else.
    if (!surrounders.empty()) {
      const glm::dvec2 centre(0.5 * (w.x0 + w.x1), 0.5 * (w.y0 + w.y1));
      std::uint32_t s = surrounders[0];
      for (std::uint32_t k : surrounders)
        if (scene.triangles[k].depth_at(centre) < scene.triangles[s].depth_at(centre)) s = k;
      bool front = true;
      for (std::uint32_t k : list)
        if (k != s && !in_front(s, k, w)) {
          front = false;
          break;
        }
      if (front) {
        fill(w, s);
        return true;
      }
    }
    // 5. A single pixel.
    if (w.x1 - w.x0 == 1 && w.y1 - w.y0 == 1) {
      ++pixel_windows;
      const glm::dvec2 q(w.x0 + 0.5, w.y0 + 0.5);
      std::int32_t best = -1;
      double best_z = 0.0;
      for (std::uint32_t k : list) {
        const ProjectedTriangle& t = scene.triangles[k];
        bool covered = false;
        scan_convert_triangle(t.p[0], t.p[1], t.p[2], w, [&](int, int, int) { covered = true; });
        if (!covered) continue;
        const double z = t.depth_at(q);
        if (best < 0 || z < best_z || (z == best_z && std::int32_t(k) < best)) {
          best = static_cast<std::int32_t>(k);
          best_z = z;
        }
      }
      if (best >= 0) {
        buffer.triangle[buffer.index(w.x0, w.y0)] = best;
        buffer.depth[buffer.index(w.x0, w.y0)] = best_z;
      }
      return true;
    }
    return false;
  }
};

}  // namespace

VisibilityBuffer solve_warnock(const ProjectedScene& scene, SolverStats& stats) {
  const Camera& camera = scene.view.camera;
  VisibilityBuffer buffer(camera.width, camera.height);
  Warnock w{scene, buffer,
            core::ProgressTask("warnock solver", double(camera.width) * double(camera.height))};
  std::vector<std::uint32_t> all(scene.triangles.size());
  for (std::size_t k = 0; k < all.size(); ++k) all[k] = static_cast<std::uint32_t>(k);
  w.subdivide({0, 0, camera.width, camera.height}, all);
  stats.add("windows", w.windows);
  stats.add("subdivisions", w.subdivisions);
  stats.add("pixel_windows", w.pixel_windows);
  stats.add("classifications", w.classifications);
  return buffer;
}

}  // namespace sightline::visibility
