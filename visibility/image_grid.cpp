#include "visibility/image_grid.h"

#include <algorithm>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace sightline::visibility {

ImageGrid::ImageGrid(std::span<const Box2> boxes, std::size_t target_cells,
                     std::span<const float> keys) {
  for (const Box2& b : boxes)
    if (!b.empty()) {
      box_.add(b.lo);
      box_.add(b.hi);
    }
  if (box_.empty()) return;
  const double w = std::max(box_.hi.x - box_.lo.x, 1e-9);
  const double h = std::max(box_.hi.y - box_.lo.y, 1e-9);
  const double cells = static_cast<double>(std::clamp<std::size_t>(target_cells, 1, 1u << 22));
  const double side = std::sqrt(w * h / cells);
  // Clamped as doubles: a scene far out (or not finite) gives ratios beyond int.
  auto cells_along = [](double ratio) {
    const double c = std::ceil(ratio);
    return c >= 1.0 ? (c < 65536.0 ? static_cast<int>(c) : 1 << 16) : 1;  // NaN: 1
  };
  nx_ = cells_along(w / side);
  ny_ = cells_along(h / side);
  sx_ = nx_ / w;
  sy_ = ny_ / h;
  const std::size_t n_cells = static_cast<std::size_t>(nx_) * ny_;
  const std::size_t large_cells = std::max<std::size_t>(n_cells / 4, 16);
  auto range = [&](const Box2& b, int& c0, int& c1, int& r0, int& r1) {
    c0 = column(b.lo.x);
    c1 = column(b.hi.x);
    r0 = row(b.lo.y);
    r1 = row(b.hi.y);
    return static_cast<std::size_t>(c1 - c0 + 1) * static_cast<std::size_t>(r1 - r0 + 1);
  };
  start_.assign(n_cells + 1, 0);
  // Pass 1 counts the items per cell, pass 2 files them.
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    if (boxes[i].empty()) continue;
    int c0, c1, r0, r1;
    if (range(boxes[i], c0, c1, r0, r1) > large_cells) {
      large_.push_back(static_cast<std::uint32_t>(i));
      continue;
    }
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) ++start_[static_cast<std::size_t>(r) * nx_ + c + 1];
  }
  for (std::size_t c = 0; c < n_cells; ++c) start_[c + 1] += start_[c];
  items_.resize(start_[n_cells]);
  core::BigVector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    if (boxes[i].empty()) continue;
    int c0, c1, r0, r1;
    if (range(boxes[i], c0, c1, r0, r1) > large_cells) continue;
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c)
        items_[fill[static_cast<std::size_t>(r) * nx_ + c]++] = static_cast<std::uint32_t>(i);
  }
  if (keys.empty()) return;
  // Each cell by increasing key.
  keys_.resize(items_.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n_cells, 1024),
                    [&](const tbb::blocked_range<std::size_t>& block) {
                      for (std::size_t cell = block.begin(); cell != block.end(); ++cell) {
                        auto* first = items_.data() + start_[cell];
                        auto* last = items_.data() + start_[cell + 1];
                        std::sort(first, last, [&](std::uint32_t x, std::uint32_t y) {
                          return keys[x] < keys[y];
                        });
                        for (auto* it = first; it != last; ++it)
                          keys_[it - items_.data()] = keys[*it];
                      }
                    });
}

}  // namespace sightline::visibility
