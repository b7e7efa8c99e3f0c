#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace sightline::visibility {

// The one fill rule of the hidden-surface solvers. A pixel (x, y) is covered
// by a polygon when its centre (x + 1/2, y + 1/2) lies inside, with ties
// broken by a top-left rule: a centre on a left or top edge is inside, one on
// a right or bottom edge is not. Each edge is evaluated in a canonical
// direction (from its lower end to its upper end in y), so the two polygons
// that share an edge compute the same crossings bit for bit and cover each
// pixel centre on it exactly once: identical answers give identical pixels,
// whichever solver produced them.

// A window of pixels: columns [x0, x1), rows [y0, y1).
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x0 >= x1 || y0 >= y1; }
};

// The first index i in [lo, hi] whose centre i + 1/2 is at or after v:
// ceil(v - 1/2) clamped (for integers, ceil(u) > lo iff u > lo, and
// ceil(u) >= hi iff u > hi - 1), the ceiling then taken in int range by
// truncation (toward zero: the ceiling already for u < 0) and a step up.
inline int first_center_at_or_after(double v, int lo, int hi) {
  const double u = v - 0.5;
  if (!(u > lo)) return lo;  // (also NaN)
  if (u > hi - 1.0) return hi;
  const int t = static_cast<int>(u);
  return t + (t < u ? 1 : 0);
}

// A polygon edge that is not horizontal, from its lower end (y0) to its upper
// end (y1 > y0); `winding` is +1 when the polygon runs it upward.
struct ScanEdge {
  double x0, y0, y1, dxdy;
  int winding;

  ScanEdge(const glm::dvec2& a, const glm::dvec2& b)
      : x0(a.y < b.y ? a.x : b.x),
        y0(std::min(a.y, b.y)),
        y1(std::max(a.y, b.y)),
        dxdy(a.y < b.y ? (b.x - a.x) / (b.y - a.y) : (a.x - b.x) / (a.y - b.y)),
        winding(a.y < b.y ? 1 : -1) {}
  // Whether the scan line through row centres at height yc meets the edge: the
  // half-open range [y0, y1).
  bool active(double yc) const { return y0 <= yc && yc < y1; }
  double x_at(double yc) const { return x0 + (yc - y0) * dxdy; }
};

// Calls span(row, x_begin, x_end) (x_begin < x_end) for the runs of pixels of
// `clip` that the triangle (a, b, c) covers, row by row from the top; the
// triangle's orientation does not matter.
template <class Span>
void scan_convert_triangle(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c,
                           const PixelRect& clip, Span&& span) {
  // 1. Sort the corners by y: the long edge v0-v2 is active on every row the
  //    triangle covers, and one of v0-v1 and v1-v2 beside it.
  std::array<glm::dvec2, 3> v = {a, b, c};
  if (v[1].y < v[0].y) std::swap(v[0], v[1]);
  if (v[2].y < v[1].y) std::swap(v[1], v[2]);
  if (v[1].y < v[0].y) std::swap(v[0], v[1]);
  if (!(v[0].y < v[2].y)) return;  // flat: covers no centre (or is not finite)
  // 2. The rows whose centres lie in [v0.y, v2.y).
  const int r0 = first_center_at_or_after(v[0].y, clip.y0, clip.y1);
  const int r1 = first_center_at_or_after(v[2].y, clip.y0, clip.y1);
  if (r0 >= r1) return;
  const ScanEdge e02(v[0], v[2]);
  const bool has01 = v[0].y < v[1].y, has12 = v[1].y < v[2].y;
  const ScanEdge e01 = has01 ? ScanEdge(v[0], v[1]) : e02;
  const ScanEdge e12 = has12 ? ScanEdge(v[1], v[2]) : e02;
  // 3. Per row, the centres between the two crossings: [left, right).
  for (int r = r0; r < r1; ++r) {
    const double yc = r + 0.5;
    const double xa = e02.x_at(yc);
    const double xb = yc < v[1].y ? e01.x_at(yc) : e12.x_at(yc);
    const int x0 = first_center_at_or_after(std::min(xa, xb), clip.x0, clip.x1);
    const int x1 = first_center_at_or_after(std::max(xa, xb), clip.x0, clip.x1);
    if (x0 < x1) span(r, x0, x1);
  }
}

// As scan_convert_triangle for any simple polygon (a split or clipped piece),
// by the non-zero winding rule over the crossings of each row; a triangle gives
// exactly the pixels of scan_convert_triangle.
template <class Span>
void scan_convert_polygon(std::span<const glm::dvec2> polygon, const PixelRect& clip, Span&& span) {
  const std::size_t n = polygon.size();
  if (n < 3) return;
  if (n == 3) return scan_convert_triangle(polygon[0], polygon[1], polygon[2], clip, span);
  thread_local std::vector<ScanEdge> edges;
  thread_local std::vector<std::pair<double, int>> crossings;
  edges.clear();
  double lo = 1e300, hi = -1e300;
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec2 &a = polygon[i], &b = polygon[(i + 1) % n];
    if (a.y == b.y) continue;
    edges.emplace_back(a, b);
    lo = std::min(lo, edges.back().y0);
    hi = std::max(hi, edges.back().y1);
  }
  if (!(lo < hi)) return;
  const int r0 = first_center_at_or_after(lo, clip.y0, clip.y1);
  const int r1 = first_center_at_or_after(hi, clip.y0, clip.y1);
  for (int r = r0; r < r1; ++r) {
    const double yc = r + 0.5;
    crossings.clear();
    for (const ScanEdge& e : edges)
      if (e.active(yc)) crossings.emplace_back(e.x_at(yc), e.winding);
    std::sort(crossings.begin(), crossings.end());
    int winding = 0;
    for (std::size_t k = 0; k + 1 < crossings.size(); ++k) {
      winding += crossings[k].second;
      if (winding == 0) continue;
      const int x0 = first_center_at_or_after(crossings[k].first, clip.x0, clip.x1);
      const int x1 = first_center_at_or_after(crossings[k + 1].first, clip.x0, clip.x1);
      if (x0 < x1) span(r, x0, x1);
    }
  }
}

}  // namespace sightline::visibility
