// The A-buffer (Carpenter, "The A-buffer, an antialiased hidden surface
// method", SIGGRAPH 1984), with coverage masks of S x S subsamples placed on a
// regular grid, so that its answer is checkable against the z-buffer at S
// times the size.
//   1. Sort the triangles into square tiles of pixels by their image boxes,
//      each tile's in increasing order; the tiles are then done in parallel.
//   2. In a tile, scan-convert each triangle over the subsample grid with the
//      shared fill rule, gathering the subsamples it covers in each pixel of a
//      row of pixels into one mask, and insert each mask as a fragment into
//      its pixel's list: unless it lies wholly behind a fragment that covers
//      the whole pixel; a fragment that covers the whole pixel unlinks those
//      wholly behind it.
//   3. Resolve each pixel of the tile: at every subsample, the nearest
//      fragment covering it; the pixel keeps one fragment per triangle seen,
//      with the mask of the subsamples it won.
#include "visibility/a_buffer.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "core/input_error.h"
#include "core/memory_budget.h"
#include "core/progress.h"
#include "visibility/scan_convert.h"

namespace sightline::visibility {

namespace {

// A fragment in a pixel's list before resolution.
struct ListNode {
  std::int32_t triangle;
  std::int32_t next;  // -1 ends the list
  std::uint64_t mask;
  double near, far;  // depth_range of the triangle over the pixel
};

// The least and greatest depth of t's plane at the subsample centres of
// pixel (x, y), widened by the rounding of depth_at, so that a fragment is
// only ever discarded behind another where it is farther at every subsample.
std::pair<double, double> depth_range(const ProjectedTriangle& t, int x, int y, int samples) {
  const double ax0 = t.plane.x * (samples * double(x) + 0.5),
               ax1 = t.plane.x * (samples * double(x) + samples - 0.5);
  const double by0 = t.plane.y * (samples * double(y) + 0.5),
               by1 = t.plane.y * (samples * double(y) + samples - 0.5);
  const double slack = 1e-14 * (std::max(std::abs(ax0), std::abs(ax1)) +
                                std::max(std::abs(by0), std::abs(by1)) + std::abs(t.plane.z));
  return {std::min(ax0, ax1) + std::min(by0, by1) + t.plane.z - slack,
          std::max(ax0, ax1) + std::max(by0, by1) + t.plane.z + slack};
}

// The side of the square tiles of pixels that are resolved each on its own,
// in parallel: a tile's lists stay in cache.
constexpr int kTile = 32;

// The per-pixel lists of step 2 over one tile, made again for each tile.
class FragmentLists {
 public:
  FragmentLists(const ProjectedScene& fine, int samples, std::size_t max_nodes)
      : fine_(fine),
        samples_(samples),
        full_(subsample_mask(samples)),
        max_nodes_(max_nodes),
        row_(kTile, 0) {}

  void reset(const PixelRect& tile) {
    tile_ = tile;
    const std::size_t n = std::size_t(tile.x1 - tile.x0) * std::size_t(tile.y1 - tile.y0);
    head_.assign(n, -1);
    front_.assign(n, std::numeric_limits<double>::infinity());
    nodes_.clear();
    free_ = -1;
    live_ = 0;
  }

  // 2. Triangle k over the tile's subsample grid: the subsamples it covers
  //    in each pixel of a row of pixels gathered into one mask, each mask
  //    inserted as a fragment.
  void add_triangle(std::int32_t k) {
    const ProjectedTriangle& t = fine_.triangles[k];
    const int s = samples_;
    const PixelRect grid{tile_.x0 * s, tile_.y0 * s, tile_.x1 * s, tile_.y1 * s};
    int pixel_row = -1, lo = tile_.x1, hi = tile_.x0 - 1;  // the touched pixels of pixel_row
    auto flush = [&] {
      for (int x = lo; x <= hi; ++x)
        if (row_[x - tile_.x0] != 0) {
          insert(x, pixel_row, k, row_[x - tile_.x0]);
          row_[x - tile_.x0] = 0;
        }
      lo = tile_.x1;
      hi = tile_.x0 - 1;
    };
    scan_convert_triangle(
        {t.p[0].x, t.p[0].y}, {t.p[1].x, t.p[1].y}, {t.p[2].x, t.p[2].y}, grid,
        [&](int r, int x0, int x1) {
          if (r / s != pixel_row) {
            flush();
            pixel_row = r / s;
          }
          const int j = r % s;
          const int first = x0 / s, last = (x1 - 1) / s;
          for (int x = first; x <= last; ++x) {
            const int i0 = std::max(x0, x * s) - x * s, i1 = std::min(x1, x * s + s) - x * s;
            row_[x - tile_.x0] |= ((std::uint64_t{1} << (i1 - i0)) - 1) << (j * s + i0);
          }
          lo = std::min(lo, first);
          hi = std::max(hi, last);
        });
    flush();
  }

  // 3. Pixel (x, y) of the tile resolved: at every subsample covered, the
  //    nearest fragment covering it; of equal depths the lower triangle index
  //    (the z-buffer's first); a depth that is not finite never wins, as it
  //    never passes the z-buffer's test. Appends to `out` one fragment per
  //    triangle seen, with the mask of the subsamples it won, and returns how
  //    many fragments the pixel held.
  std::size_t resolve_pixel(int x, int y,
                            std::vector<std::pair<std::int32_t, std::uint64_t>>& out) {
    const int s = samples_;
    candidates_.clear();
    // The subsamples covered, and those covered more than once: only these
    // are decided by depth.
    std::uint64_t covered = 0, contested = 0;
    bool all_finite = true;
    for (std::int32_t n = head_[slot(x, y)]; n >= 0; n = nodes_[n].next) {
      const ListNode& f = nodes_[n];
      candidates_.push_back({std::isnan(f.near) ? std::numeric_limits<double>::infinity() : f.near,
                             f.triangle, f.mask, 0});
      all_finite = all_finite && std::isfinite(f.near) && std::isfinite(f.far);
      contested |= covered & f.mask;
      covered |= f.mask;
    }
    if (!all_finite) contested = covered;  // (not finite: decided by depth_at, never winning)
    // A subsample that one fragment alone covers is that fragment's.
    for (Candidate& c : candidates_) c.won = c.mask & ~contested;
    if (contested != 0) {
      // The fragments in order of their least depth over the pixel: the
      // search at a subsample stops at the first that cannot be nearer than
      // the best.
      std::sort(candidates_.begin(), candidates_.end(),
                [](const Candidate& a, const Candidate& b) { return a.near < b.near; });
      for (std::uint64_t m = contested; m != 0; m &= m - 1) {
        const int b = std::countr_zero(m);
        const glm::dvec2 q(s * double(x) + b % s + 0.5, s * double(y) + b / s + 0.5);
        const std::uint64_t bit = std::uint64_t{1} << b;
        Candidate* best = nullptr;
        double nearest = std::numeric_limits<double>::infinity();
        for (Candidate& c : candidates_) {
          if (c.near > nearest) break;
          if (!(c.mask & bit)) continue;
          const double z = fine_.triangles[c.triangle].depth_at(q);
          if (z < nearest || (z == nearest && best && c.triangle < best->triangle)) {
            nearest = z;
            best = &c;
          }
        }
        if (best) best->won |= bit;
      }
    }
    // One fragment per triangle seen, in the order of the first subsample
    // each won.
    const std::size_t before = out.size();
    for (const Candidate& c : candidates_)
      if (c.won != 0) out.emplace_back(c.triangle, c.won);
    std::sort(out.begin() + std::ptrdiff_t(before), out.end(), [](const auto& a, const auto& b) {
      return std::countr_zero(a.second) < std::countr_zero(b.second);
    });
    return candidates_.size();
  }

  std::uint64_t live() const { return live_; }
  // Since construction: fragments discarded, and the most list nodes a tile held.
  std::uint64_t discarded() const { return discarded_; }
  std::size_t largest() const { return largest_; }

 private:
  // A fragment being resolved.
  struct Candidate {
    double near;  // the least depth over the pixel
    std::int32_t triangle;
    std::uint64_t mask;
    std::uint64_t won;  // the subsamples where it is nearest
  };

  // One fragment of triangle k in pixel (x, y) of the tile, unless it lies
  // wholly behind a fragment covering the pixel; one covering the pixel
  // unlinks those wholly behind it.
  void insert(int x, int y, std::int32_t k, std::uint64_t mask) {
    const std::size_t p = slot(x, y);
    const ProjectedTriangle& t = fine_.triangles[k];
    const auto [near, far] = depth_range(t, x, y, samples_);
    if (near > front_[p]) {  // wholly behind a fragment covering the pixel
      ++discarded_;
      return;
    }
    if (mask == full_ && far < front_[p]) {
      front_[p] = far;
      for (std::int32_t* link = &head_[p]; *link >= 0;) {
        const std::int32_t n = *link;
        if (nodes_[n].near > far) {
          *link = nodes_[n].next;
          nodes_[n].next = free_;
          free_ = n;
          ++discarded_;
          --live_;
        } else {
          link = &nodes_[n].next;
        }
      }
    }
    std::int32_t n = free_;
    if (n >= 0) {
      free_ = nodes_[n].next;
    } else {
      if (nodes_.size() >= max_nodes_)
        throw core::InputError(
            "abuffer: more than " + std::to_string(nodes_.size()) + " fragments (" +
            std::to_string(nodes_.size() * sizeof(ListNode)) + " bytes) in one tile of " +
            std::to_string(kTile) + " x " + std::to_string(kTile) + " pixels for " +
            std::to_string(fine_.triangles.size()) +
            " triangles: too many overlap in the same pixels for the memory budget; use zbuffer "
            "with --antialias, which takes the same subsamples in fixed memory");
      n = static_cast<std::int32_t>(nodes_.size());
      nodes_.push_back({});
      largest_ = std::max(largest_, nodes_.size());
    }
    nodes_[n] = {k, head_[p], mask, near, far};
    head_[p] = n;
    ++live_;
  }

  std::size_t slot(int x, int y) const {
    return std::size_t(y - tile_.y0) * std::size_t(tile_.x1 - tile_.x0) + std::size_t(x - tile_.x0);
  }

  const ProjectedScene& fine_;
  int samples_;
  std::uint64_t full_;
  std::size_t max_nodes_;
  PixelRect tile_;
  std::vector<std::int32_t> head_;
  std::vector<double> front_;  // the far depth of the nearest fragment covering the pixel
  std::vector<ListNode> nodes_;
  std::int32_t free_ = -1;
  std::uint64_t live_ = 0, discarded_ = 0;
  std::size_t largest_ = 0;
  std::vector<std::uint64_t> row_;  // the masks of a row of pixels, indexed from tile_.x0
  std::vector<Candidate> candidates_;
};

// The pixels whose subsample centres the triangle's image box may hold,
// clipped to the image; empty when it has no area or is not finite.
PixelRect pixel_box(const ProjectedTriangle& t, int samples, int width, int height) {
  const double x0 = std::min({t.p[0].x, t.p[1].x, t.p[2].x}),
               x1 = std::max({t.p[0].x, t.p[1].x, t.p[2].x});
  const double y0 = std::min({t.p[0].y, t.p[1].y, t.p[2].y}),
               y1 = std::max({t.p[0].y, t.p[1].y, t.p[2].y});
  if (!(x0 < x1) || !(y0 < y1)) return {};
  auto first = [&](double v, int n) {
    return int(std::clamp(std::floor((v - 0.5) / samples), 0.0, double(n)));
  };
  auto last = [&](double v, int n) {
    return int(std::clamp(std::floor((v + 0.5) / samples) + 1.0, 0.0, double(n)));
  };
  return {first(x0, width), first(y0, height), last(x1, width), last(y1, height)};
}

// The triangles of each tile of `tiles_x` x `tiles_y`: tile t's are
// triangles[start[t] .. start[t + 1]), in increasing order, so that ties
// resolve as in the z-buffer.
struct TileLists {
  std::vector<std::uint32_t> start;
  core::BigBuffer<std::uint32_t> triangles;
};

// 1. The tiles each triangle's box reaches, then the triangles counted and
//    laid out tile by tile (all in parallel).
TileLists bin_triangles(const ProjectedScene& fine, int samples, int width, int height, int tiles_x,
                        int tiles_y) {
  struct TileBox {
    std::uint16_t x0, y0, x1, y1;  // tiles [x0, x1] x [y0, y1]; x0 > x1 for none
  };
  core::BigBuffer<TileBox> reach(fine.triangles.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, reach.size(), 1 << 14), [&](const auto& r) {
    for (std::size_t k = r.begin(); k < r.end(); ++k) {
      const PixelRect box = pixel_box(fine.triangles[k], samples, width, height);
      reach[k] = box.empty() ? TileBox{1, 0, 0, 0}
                             : TileBox{std::uint16_t(box.x0 / kTile), std::uint16_t(box.y0 / kTile),
                                       std::uint16_t((box.x1 - 1) / kTile),
                                       std::uint16_t((box.y1 - 1) / kTile)};
    }
  });
  auto for_each_tile = [&](std::size_t k, auto&& f) {
    const TileBox b = reach[k];
    for (int ty = b.y0; ty <= b.y1; ++ty)
      for (int tx = b.x0; tx <= b.x1; ++tx)
        f(std::size_t(ty) * std::size_t(tiles_x) + std::size_t(tx));
  };
  const std::size_t tiles = std::size_t(tiles_x) * std::size_t(tiles_y);
  // Blocks of triangles (of 64K or more, a few per thread) counted per tile
  // in parallel; a block's triangles of a tile then go after those of the
  // blocks before it, in order. Per block and tile: its count, then its place.
  const std::size_t n = fine.triangles.size();
  const std::size_t most = 4 * std::size_t(std::max(1, tbb::this_task_arena::max_concurrency()));
  const std::size_t blocks = std::clamp<std::size_t>((n + 65535) / 65536, 1, most);
  const std::size_t block = (n + blocks - 1) / blocks;
  std::vector<std::uint32_t> at(blocks * tiles, 0);
  auto block_range = [&](std::size_t b) {
    return std::pair(std::min(n, b * block), std::min(n, (b + 1) * block));
  };
  tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t b) {
    std::uint32_t* count = at.data() + b * tiles;
    const auto [begin, end] = block_range(b);
    for (std::size_t k = begin; k < end; ++k) for_each_tile(k, [&](std::size_t t) { ++count[t]; });
  });
  TileLists lists;
  lists.start.assign(tiles + 1, 0);
  for (std::size_t t = 0; t < tiles; ++t) {
    std::uint32_t next = lists.start[t];
    for (std::size_t b = 0; b < blocks; ++b) {
      const std::uint32_t count = at[b * tiles + t];
      at[b * tiles + t] = next;
      next += count;
    }
    lists.start[t + 1] = next;
  }
  lists.triangles.resize(lists.start[tiles]);
  tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t b) {
    std::uint32_t* place = at.data() + b * tiles;
    const auto [begin, end] = block_range(b);
    for (std::size_t k = begin; k < end; ++k)
      for_each_tile(k, [&](std::size_t t) { lists.triangles[place[t]++] = std::uint32_t(k); });
  });
  return lists;
}

}  // namespace

std::uint64_t subsample_mask(int samples) {
  const int bits = samples * samples;
  return bits == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << bits) - 1;
}

FragmentBuffer solve_a_buffer_fragments(const ProjectedScene& fine, int samples,
                                        SolverStats& stats) {
  if (samples < 1 || samples > kMaxFragmentSamples)
    throw core::InputError("abuffer: " + std::to_string(samples) +
                           " subsamples a side; expected 1 to " +
                           std::to_string(kMaxFragmentSamples));
  const Camera& camera = fine.view.camera;
  FragmentBuffer out;
  out.width = camera.width / samples;
  out.height = camera.height / samples;
  out.samples = samples;
  const int s = samples;
  const int tiles_x = (out.width + kTile - 1) / kTile, tiles_y = (out.height + kTile - 1) / kTile;
  const std::size_t tiles = std::size_t(tiles_x) * std::size_t(tiles_y);

  const TileLists binned = bin_triangles(fine, s, out.width, out.height, tiles_x, tiles_y);

  // 2-3. Each tile: its triangles inserted, then its pixels resolved into the
  //      tile's fragments, pixel by pixel; the pixel counts into out.first.
  const std::size_t pixels = std::size_t(out.width) * std::size_t(out.height);
  out.first.assign(pixels + 1, 0);
  std::vector<std::vector<std::pair<std::int32_t, std::uint64_t>>> resolved(tiles);
  const std::size_t max_nodes = core::memory_budget_bytes() / 2 / sizeof(ListNode) /
                                std::size_t(std::max(1, tbb::this_task_arena::max_concurrency()));
  std::atomic<std::uint64_t> kept{0}, discarded{0}, largest_pixel{0}, list_bytes{0};
  core::ProgressTask progress("abuffer solver", double(tiles));
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, tiles, 1), [&](const auto& range) {
    FragmentLists lists(fine, s, max_nodes);
    std::uint64_t range_kept = 0, range_largest = 0;
    for (std::size_t tile = range.begin(); tile < range.end(); ++tile) {
      const int tx0 = int(tile % tiles_x) * kTile, ty0 = int(tile / tiles_x) * kTile;
      const PixelRect rect{tx0, ty0, std::min(tx0 + kTile, out.width),
                           std::min(ty0 + kTile, out.height)};
      lists.reset(rect);
      for (std::uint32_t i = binned.start[tile]; i < binned.start[tile + 1]; ++i)
        lists.add_triangle(static_cast<std::int32_t>(binned.triangles[i]));
      range_kept += lists.live();
      auto& fragments = resolved[tile];
      for (int y = rect.y0; y < rect.y1; ++y)
        for (int x = rect.x0; x < rect.x1; ++x) {
          const std::size_t before = fragments.size();
          range_largest =
              std::max<std::uint64_t>(range_largest, lists.resolve_pixel(x, y, fragments));
          out.first[out.index(x, y) + 1] = static_cast<std::uint32_t>(fragments.size() - before);
        }
    }
    kept += range_kept;
    discarded += lists.discarded();
    list_bytes += lists.largest() * sizeof(ListNode);
    std::uint64_t seen = largest_pixel.load();
    while (range_largest > seen && !largest_pixel.compare_exchange_weak(seen, range_largest)) {
    }
    progress.advance(double(range.size()));
  });

  // The tiles' fragments laid out pixel by pixel.
  for (std::size_t p = 0; p < pixels; ++p) out.first[p + 1] += out.first[p];
  out.triangle.resize(out.first[pixels]);
  out.mask.resize(out.first[pixels]);
  tbb::parallel_for(std::size_t{0}, tiles, [&](std::size_t tile) {
    const int tx0 = int(tile % tiles_x) * kTile, ty0 = int(tile / tiles_x) * kTile;
    std::size_t from = 0;
    for (int y = ty0; y < std::min(ty0 + kTile, out.height); ++y)
      for (int x = tx0; x < std::min(tx0 + kTile, out.width); ++x) {
        const std::size_t p = out.index(x, y);
        for (std::uint32_t f = out.first[p]; f < out.first[p + 1]; ++f, ++from) {
          out.triangle[f] = resolved[tile][from].first;
          out.mask[f] = resolved[tile][from].second;
        }
      }
  });
  stats.add("fragments", kept);
  stats.add("max_fragments_per_pixel", largest_pixel);
  stats.add("fragment_bytes", list_bytes);
  stats.add("discarded", discarded);
  stats.add("resolved_fragments", out.first[pixels]);
  return out;
}

VisibilityBuffer subsample_buffer(const ProjectedScene& fine, const FragmentBuffer& fragments) {
  const int s = fragments.samples;
  VisibilityBuffer buffer(fragments.width * s, fragments.height * s);
  tbb::parallel_for(0, fragments.height, [&](int y) {
    for (int x = 0; x < fragments.width; ++x) {
      const std::size_t p = fragments.index(x, y);
      for (std::uint32_t f = fragments.first[p]; f < fragments.first[p + 1]; ++f)
        for (int b = 0; b < s * s; ++b) {
          if (!(fragments.mask[f] & (std::uint64_t{1} << b))) continue;
          const int fx = s * x + b % s, fy = s * y + b / s;
          const std::size_t i = buffer.index(fx, fy);
          buffer.triangle[i] = fragments.triangle[f];
          buffer.depth[i] = fine.triangles[fragments.triangle[f]].depth_at({fx + 0.5, fy + 0.5});
        }
    }
  });
  return buffer;
}

VisibilityBuffer solve_a_buffer(const ProjectedScene& scene, SolverStats& stats) {
  return subsample_buffer(scene, solve_a_buffer_fragments(scene, 1, stats));
}

}  // namespace sightline::visibility
