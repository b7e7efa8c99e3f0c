#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "core/big_vector.h"

namespace sightline::visibility {

// An axis-aligned box in the image plane.
struct Box2 {
  glm::dvec2 lo{1e300, 1e300}, hi{-1e300, -1e300};
  void add(const glm::dvec2& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  bool empty() const { return lo.x > hi.x || lo.y > hi.y; }
  bool overlaps(const Box2& o) const {
    return lo.x <= o.hi.x && o.lo.x <= hi.x && lo.y <= o.hi.y && o.lo.y <= hi.y;
  }
};

// A uniform grid over the image plane that lists, per cell, the items whose
// boxes overlap it: the spatial index that lets each line meet only the faces
// near it, so that the cost of a drawing grows close to linearly with the
// scene. Items whose boxes would cover more than a quarter of the grid are
// kept in one list that every query returns.
class ImageGrid {
 public:
  ImageGrid() = default;
  // About `target_cells` cells over the union of the boxes (at most 2^22).
  // With `keys` (one per box, such as a nearest depth) each cell lists its
  // items by increasing key, so that queries can stop at a key bound.
  ImageGrid(std::span<const Box2> boxes, std::size_t target_cells,
            std::span<const float> keys = {});

  // Calls visit(item) for every item whose cell range meets the segment a-b,
  // possibly more than once for one item; the caller removes repeats.
  template <class Visit>
  void for_each_near_segment(const glm::dvec2& a, const glm::dvec2& b, Visit&& visit) const;
  // Calls visit(item) for every item filed in a cell that the box meets, and
  // the large ones, possibly more than once for one item.
  template <class Visit>
  void for_each_in_box(const Box2& box, Visit&& visit) const;
  // For a grid with keys: visit(item) for the items of the cell holding p,
  // or of the cells near the segment, leaving out the filed items whose key is
  // at least `bound` (large items are always visited).
  template <class Visit>
  void for_each_at_point_below(const glm::dvec2& p, double bound, Visit&& visit) const;
  template <class Visit>
  void for_each_near_segment_below(const glm::dvec2& a, const glm::dvec2& b, double bound,
                                   Visit&& visit) const;

 private:
  int column(double x) const;
  int row(double y) const;
  template <class Visit>
  void visit_cells(int row, int c0, int c1, Visit& visit) const;
  template <class Visit>
  void visit_cells_below(int row, int c0, int c1, double bound, Visit& visit) const;
  // The cells along the segment, row by row: visit_row(row, c0, c1).
  template <class VisitRow>
  void segment_rows(const glm::dvec2& a, const glm::dvec2& b, VisitRow&& visit_row) const;

  Box2 box_;
  int nx_ = 0, ny_ = 0;
  double sx_ = 1.0, sy_ = 1.0;            // cells per pixel
  core::BigVector<std::uint32_t> start_;  // CSR offsets, one per cell plus one
  core::BigVector<std::uint32_t> items_;
  core::BigVector<float> keys_;  // per filed item, when the grid has keys
  std::vector<std::uint32_t> large_;
};

inline int ImageGrid::column(double x) const {
  const double c = (x - box_.lo.x) * sx_;
  return !(c > 0.0) ? 0 : c >= nx_ - 1 ? nx_ - 1 : static_cast<int>(c);  // NaN: 0
}
inline int ImageGrid::row(double y) const {
  const double r = (y - box_.lo.y) * sy_;
  return !(r > 0.0) ? 0 : r >= ny_ - 1 ? ny_ - 1 : static_cast<int>(r);  // NaN: 0
}

template <class Visit>
void ImageGrid::visit_cells(int r, int c0, int c1, Visit& visit) const {
  for (int c = c0; c <= c1; ++c) {
    const std::size_t cell = static_cast<std::size_t>(r) * nx_ + c;
    for (std::uint32_t i = start_[cell]; i < start_[cell + 1]; ++i) visit(items_[i]);
  }
}

template <class Visit>
void ImageGrid::visit_cells_below(int r, int c0, int c1, double bound, Visit& visit) const {
  for (int c = c0; c <= c1; ++c) {
    const std::size_t cell = static_cast<std::size_t>(r) * nx_ + c;
    for (std::uint32_t i = start_[cell]; i < start_[cell + 1] && keys_[i] < bound; ++i)
      visit(items_[i]);
  }
}

template <class VisitRow>
void ImageGrid::segment_rows(const glm::dvec2& a, const glm::dvec2& b, VisitRow&& visit_row) const {
  if (nx_ == 0) return;
  Box2 s;
  s.add(a);
  s.add(b);
  if (!s.overlaps(box_)) return;
  const int r0 = row(s.lo.y), r1 = row(s.hi.y);
  if (r0 == r1 || a.y == b.y) {
    for (int r = r0; r <= r1; ++r) visit_row(r, column(s.lo.x), column(s.hi.x));
    return;
  }
  // Row by row, the columns the segment passes within the row's band.
  const double dxdy = (b.x - a.x) / (b.y - a.y);
  for (int r = r0; r <= r1; ++r) {
    const double y0 = std::max(s.lo.y, box_.lo.y + r / sy_);
    const double y1 = std::min(s.hi.y, box_.lo.y + (r + 1) / sy_);
    const double xa = a.x + (y0 - a.y) * dxdy, xb = a.x + (y1 - a.y) * dxdy;
    // A hair wider than the band's x-range, against rounding.
    const double slack = 1e-9 * (std::abs(xa) + std::abs(xb) + 1.0);
    visit_row(r, column(std::min(xa, xb) - slack), column(std::max(xa, xb) + slack));
  }
}

template <class Visit>
void ImageGrid::for_each_near_segment(const glm::dvec2& a, const glm::dvec2& b,
                                      Visit&& visit) const {
  for (std::uint32_t i : large_) visit(i);
  segment_rows(a, b, [&](int r, int c0, int c1) { visit_cells(r, c0, c1, visit); });
}

template <class Visit>
void ImageGrid::for_each_near_segment_below(const glm::dvec2& a, const glm::dvec2& b, double bound,
                                            Visit&& visit) const {
  for (std::uint32_t i : large_) visit(i);
  segment_rows(a, b, [&](int r, int c0, int c1) { visit_cells_below(r, c0, c1, bound, visit); });
}

template <class Visit>
void ImageGrid::for_each_at_point_below(const glm::dvec2& p, double bound, Visit&& visit) const {
  for (std::uint32_t i : large_) visit(i);
  if (nx_ == 0) return;
  if (p.x < box_.lo.x || p.x > box_.hi.x || p.y < box_.lo.y || p.y > box_.hi.y) return;
  visit_cells_below(row(p.y), column(p.x), column(p.x), bound, visit);
}

template <class Visit>
void ImageGrid::for_each_in_box(const Box2& box, Visit&& visit) const {
  for (std::uint32_t i : large_) visit(i);
  if (nx_ == 0 || !box.overlaps(box_)) return;
  for (int r = row(box.lo.y); r <= row(box.hi.y); ++r)
    visit_cells(r, column(box.lo.x), column(box.hi.x), visit);
}

}  // namespace sightline::visibility
