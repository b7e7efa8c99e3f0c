// The A-buffer (Carpenter, "The A-buffer, an antialiased hidden surface
// method", SIGGRAPH 1984), with coverage masks of S x S subsamples placed on a
// regular grid, so that its answer is checkable against the z-buffer at S
// times the size.
//   1. Scan-convert each triangle over the subsample grid with the shared
//      fill rule, gathering the subsamples it covers in each pixel of a row of
//      pixels into one mask.
//   2. Insert each mask as a fragment into its pixel's list: unless it lies
//      wholly behind a fragment that covers the whole pixel; a fragment that
//      covers the whole pixel unlinks those wholly behind it.
//   3. Resolve each pixel: at every subsample, the nearest fragment covering
//      it; the pixel keeps one fragment per triangle seen, with the mask of the
//      subsamples it won.
#include "visibility/a_buffer.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <tbb/parallel_for.h>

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
};

std::uint64_t full_mask(int samples) {
  const int bits = samples * samples;
  return bits == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << bits) - 1;
}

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

// The per-pixel lists of step 2.
class FragmentLists {
 public:
  FragmentLists(const ProjectedScene& fine, int width, int height, int samples)
      : fine_(fine),
        width_(width),
        samples_(samples),
        full_(full_mask(samples)),
        head_(std::size_t(width) * std::size_t(height), -1),
        front_(std::size_t(width) * std::size_t(height), std::numeric_limits<double>::infinity()),
        max_nodes_(core::memory_budget_bytes() / 2 / sizeof(ListNode)) {}

  // 2. One fragment of triangle k in pixel (x, y).
  void insert(int x, int y, std::int32_t k, std::uint64_t mask) {
    const std::size_t p = std::size_t(y) * std::size_t(width_) + x;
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
        const ProjectedTriangle& behind = fine_.triangles[nodes_[n].triangle];
        if (depth_range(behind, x, y, samples_).first > far) {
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
      if (nodes_.size() >= max_nodes_ || nodes_.size() >= std::size_t(INT32_MAX))
        throw core::InputError(
            "abuffer: more than " + std::to_string(nodes_.size()) + " fragments (" +
            std::to_string(nodes_.size() * sizeof(ListNode)) + " bytes) for " +
            std::to_string(fine_.triangles.size()) +
            " triangles: too many overlap in the same pixels for the memory budget; use zbuffer "
            "with --antialias, which takes the same subsamples in fixed memory");
      n = static_cast<std::int32_t>(nodes_.size());
      nodes_.push_back({});
    }
    nodes_[n] = {k, head_[p], mask};
    head_[p] = n;
    ++live_;
  }

  std::int32_t head(std::size_t p) const { return head_[p]; }
  const ListNode& node(std::int32_t n) const { return nodes_[n]; }
  std::uint64_t live() const { return live_; }
  std::uint64_t discarded() const { return discarded_; }
  std::uint64_t bytes() const {
    return nodes_.size() * sizeof(ListNode) + head_.size() * (sizeof(std::int32_t) + sizeof(double));
  }

 private:
  const ProjectedScene& fine_;
  int width_, samples_;
  std::uint64_t full_;
  core::BigVector<std::int32_t> head_;
  core::BigVector<double> front_;  // the far depth of the nearest fragment covering the pixel
  core::BigBuffer<ListNode> nodes_;
  std::int32_t free_ = -1;
  std::size_t max_nodes_;
  std::uint64_t live_ = 0, discarded_ = 0;
};

}  // namespace

FragmentBuffer solve_a_buffer_fragments(const ProjectedScene& fine, int samples,
                                        SolverStats& stats) {
  if (samples < 1 || samples > kMaxFragmentSamples)
    throw core::InputError("abuffer: " + std::to_string(samples) + " subsamples a side; expected 1 to " +
                           std::to_string(kMaxFragmentSamples));
  const Camera& camera = fine.view.camera;
  FragmentBuffer out;
  out.width = camera.width / samples;
  out.height = camera.height / samples;
  out.samples = samples;
  const int s = samples;
  FragmentLists lists(fine, out.width, out.height, s);
  const PixelRect grid{0, 0, out.width * s, out.height * s};

  // 1-2. The masks of each triangle, a row of pixels at a time.
  std::vector<std::uint64_t> row(std::size_t(out.width), 0);
  constexpr std::size_t kReportEvery = 4096;  // triangles
  core::ProgressTask progress("abuffer solver", static_cast<double>(fine.triangles.size()));
  for (std::size_t k = 0; k < fine.triangles.size(); ++k) {
    if (k % kReportEvery == kReportEvery - 1) progress.advance(kReportEvery);
    const ProjectedTriangle& t = fine.triangles[k];
    const auto id = static_cast<std::int32_t>(k);
    int pixel_row = -1, lo = out.width, hi = -1;  // the touched pixels [lo, hi] of pixel_row
    auto flush = [&] {
      for (int x = lo; x <= hi; ++x)
        if (row[x] != 0) {
          lists.insert(x, pixel_row, id, row[x]);
          row[x] = 0;
        }
      lo = out.width;
      hi = -1;
    };
    scan_convert_triangle({t.p[0].x, t.p[0].y}, {t.p[1].x, t.p[1].y}, {t.p[2].x, t.p[2].y}, grid,
                          [&](int r, int x0, int x1) {
                            if (r / s != pixel_row) {
                              flush();
                              pixel_row = r / s;
                            }
                            const int j = r % s;
                            const int first = x0 / s, last = (x1 - 1) / s;
                            for (int x = first; x <= last; ++x) {
                              const int i0 = std::max(x0, x * s) - x * s,
                                        i1 = std::min(x1, x * s + s) - x * s;
                              row[x] |= ((std::uint64_t{1} << (i1 - i0)) - 1) << (j * s + i0);
                            }
                            lo = std::min(lo, first);
                            hi = std::max(hi, last);
                          });
    flush();
  }

  // 3. Each pixel resolved at its subsamples, rows in parallel: the winners'
  //    masks, then the rows' fragments laid end to end.
  const std::size_t pixels = std::size_t(out.width) * std::size_t(out.height);
  std::vector<std::vector<std::pair<std::int32_t, std::uint64_t>>> rows(std::size_t(out.height));
  std::vector<std::uint32_t> row_largest(std::size_t(out.height), 0);
  out.first.assign(pixels + 1, 0);
  tbb::parallel_for(0, out.height, [&](int y) {
    std::vector<ListNode> list;
    std::vector<std::int32_t> winner(std::size_t(s) * s);
    auto& resolved = rows[y];
    for (int x = 0; x < out.width; ++x) {
      const std::size_t p = out.index(x, y);
      list.clear();
      for (std::int32_t n = lists.head(p); n >= 0; n = lists.node(n).next)
        list.push_back(lists.node(n));
      row_largest[y] = std::max(row_largest[y], static_cast<std::uint32_t>(list.size()));
      const std::size_t before = resolved.size();
      bool alone = list.size() == 1;
      if (alone) {
        const auto [near, far] = depth_range(fine.triangles[list[0].triangle], x, y, s);
        alone = std::isfinite(near) && std::isfinite(far);
      }
      if (alone) {
        resolved.emplace_back(list[0].triangle, list[0].mask);
      } else if (!list.empty()) {
        // The nearest fragment at each subsample; of equal depths the lower
        // triangle index (the z-buffer's first). A depth that is not finite
        // never wins, as it never passes the z-buffer's test.
        for (int j = 0; j < s; ++j)
          for (int i = 0; i < s; ++i) {
            const glm::dvec2 q(s * double(x) + i + 0.5, s * double(y) + j + 0.5);
            const std::uint64_t bit = std::uint64_t{1} << (j * s + i);
            std::int32_t best = -1;
            double nearest = std::numeric_limits<double>::infinity();
            for (const ListNode& f : list) {
              if (!(f.mask & bit)) continue;
              const double z = fine.triangles[f.triangle].depth_at(q);
              if (z < nearest || (z == nearest && best >= 0 && f.triangle < best)) {
                nearest = z;
                best = f.triangle;
              }
            }
            winner[std::size_t(j) * s + i] = best;
          }
        for (std::size_t b = 0; b < winner.size(); ++b) {
          if (winner[b] < 0) continue;
          auto seen = std::find_if(resolved.begin() + std::ptrdiff_t(before), resolved.end(),
                                   [&](const auto& f) { return f.first == winner[b]; });
          if (seen == resolved.end()) {
            resolved.emplace_back(winner[b], 0);
            seen = resolved.end() - 1;
          }
          seen->second |= std::uint64_t{1} << b;
        }
      }
      out.first[p + 1] = static_cast<std::uint32_t>(resolved.size() - before);
    }
  });
  for (std::size_t p = 0; p < pixels; ++p) out.first[p + 1] += out.first[p];
  out.triangle.resize(out.first[pixels]);
  out.mask.resize(out.first[pixels]);
  tbb::parallel_for(0, out.height, [&](int y) {
    std::size_t at = out.first[out.index(0, y)];
    for (const auto& [k, m] : rows[y]) {
      out.triangle[at] = k;
      out.mask[at++] = m;
    }
  });
  stats.add("fragments", lists.live());
  stats.add("max_fragments_per_pixel",
            row_largest.empty() ? 0 : *std::max_element(row_largest.begin(), row_largest.end()));
  stats.add("fragment_bytes", lists.bytes());
  stats.add("discarded", lists.discarded());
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
