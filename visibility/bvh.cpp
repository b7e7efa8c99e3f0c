// A bounding volume hierarchy by the binned surface area heuristic (Wald,
// "On fast Construction of SAH-based Bounding Volume Hierarchies", 2007),
// with the watertight ray-triangle test of Woop, Benthin and Wald
// ("Watertight Ray/Triangle Intersection", JCGT 2013).
// Build:
//   1. A reference per triangle: its box, rounded outward to float, and index.
//   2. Per node: bin the box centres into kBins slabs along each axis (in
//      parallel for large nodes), sweep the bins for the split with the least
//      SAH cost A_L N_L + A_R N_R, and partition the references, gathering
//      each side's bounds; ranges that the bins cannot split (or nodes deeper
//      than kSahDepth) split at the median. Subtrees over many triangles build
//      in parallel.
//   3. Triangles copied in leaf order.
// Query:
//   4. Front to back: of an interior node's children the nearer is visited
//      first, the farther is pushed with its entry distance and skipped when a
//      hit nearer than that has been found.
#include "visibility/bvh.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/parallel_reduce.h>

namespace sightline::visibility {

namespace {

constexpr int kBins = 16;
constexpr int kSahDepth = 48;              // deeper nodes split at the median: depth stays O(log n)
constexpr std::uint32_t kParallel = 4096;  // subtrees at least this large build in parallel
constexpr int kStack = 128;
constexpr std::uint32_t kAllAxes = 1u << 12;  // nodes this large are binned along all three axes

float round_down(double x) {
  const float f = static_cast<float>(x);
  return static_cast<double>(f) <= x ? f
                                     : std::nextafter(f, -std::numeric_limits<float>::infinity());
}
float round_up(double x) {
  const float f = static_cast<float>(x);
  return static_cast<double>(f) >= x ? f
                                     : std::nextafter(f, std::numeric_limits<float>::infinity());
}

struct Box {
  glm::vec3 lo{std::numeric_limits<float>::infinity()};
  glm::vec3 hi{-std::numeric_limits<float>::infinity()};
  void add(const Box& b) {
    lo = glm::min(lo, b.lo);
    hi = glm::max(hi, b.hi);
  }
  void add(const glm::vec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  float half_area() const {
    const glm::vec3 e = glm::max(hi - lo, glm::vec3(0.0f));
    return e.x * e.y + e.y * e.z + e.z * e.x;
  }
};

}  // namespace

// A triangle's box and index, moved as one while the tree is built.
struct PrimRef {
  glm::vec3 lo;
  std::uint32_t id;
  glm::vec3 hi;
  float pad;
  glm::vec3 centre2() const { return lo + hi; }  // twice the box centre
};

// Bins of one node over the three axes.
struct Bins {
  std::array<std::array<Box, kBins>, 3> box;
  std::array<std::array<std::uint32_t, kBins>, 3> count{};
  void merge(const Bins& o) {
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < kBins; ++b) {
        box[a][b].add(o.box[a][b]);
        count[a][b] += o.count[a][b];
      }
  }
};

struct Bvh::Builder {
  meshing::BigVector<PrimRef> refs;
  Node* nodes;
  // Children come in pairs at even indices (the root alone at 0, 1 unused),
  // so that a pair of 32-byte nodes shares one 64-byte cache line.
  std::atomic<std::uint32_t> next{2};
  std::atomic<int> depth{0};

  explicit Builder(Node* nodes_) : nodes(nodes_) {}

  // Bins the references along the axes whose k is not zero.
  void bin(std::uint32_t begin, std::uint32_t end, const glm::vec3& lo, const glm::vec3& k,
           Bins& bins) const {
    for (int a = 0; a < 3; ++a) {
      if (k[a] == 0.0f) continue;
      auto& box = bins.box[a];
      auto& count = bins.count[a];
      for (std::uint32_t i = begin; i < end; ++i) {
        const PrimRef& r = refs[i];
        const int b = std::clamp(static_cast<int>((r.centre2()[a] - lo[a]) * k[a]), 0, kBins - 1);
        box[b].lo = glm::min(box[b].lo, r.lo);
        box[b].hi = glm::max(box[b].hi, r.hi);
        ++count[b];
      }
    }
  }

  // Builds the subtree of `node` over refs[begin, end), whose boxes span
  // `box` and whose doubled centres span `centres`.
  void build(std::uint32_t node, std::uint32_t begin, std::uint32_t end, const Box& box,
             const Box& centres, int level) {
    Node& n = nodes[node];
    for (int a = 0; a < 3; ++a) {
      n.lo[a] = box.lo[a];
      n.hi[a] = box.hi[a];
    }
    const std::uint32_t count = end - begin;
    if (count <= kLeafSize) {
      n.first = begin;
      n.count = count;
      int d = depth.load();
      while (level > d && !depth.compare_exchange_weak(d, level)) {
      }
      return;
    }
    // 2. Bin along the three axes (in parallel for large nodes) and sweep.
    const glm::vec3 extent = centres.hi - centres.lo;
    glm::vec3 k(0.0f);
    // Small nodes are binned along the widest axis only, large ones along all three.
    const int widest = extent.x >= extent.y && extent.x >= extent.z ? 0
                       : extent.y >= extent.z                       ? 1
                                                                    : 2;
    for (int a = 0; a < 3; ++a)
      if (extent[a] > 0.0f && (count >= kAllAxes || a == widest))
        k[a] = kBins * (1.0f - 1e-6f) / extent[a];
    int best_axis = -1, best_bin = 0;
    if (level < kSahDepth) {
      Bins bins;
      if (count >= kParallel * 16) {
        bins = tbb::parallel_reduce(
            tbb::blocked_range<std::uint32_t>(begin, end, kParallel), Bins{},
            [&](const tbb::blocked_range<std::uint32_t>& r, Bins local) {
              bin(r.begin(), r.end(), centres.lo, k, local);
              return local;
            },
            [](Bins x, const Bins& y) {
              x.merge(y);
              return x;
            });
      } else {
        bin(begin, end, centres.lo, k, bins);
      }
      float best = std::numeric_limits<float>::infinity();
      for (int a = 0; a < 3; ++a) {
        if (k[a] == 0.0f) continue;
        std::array<float, kBins> right_cost{};
        Box right;
        std::uint32_t right_count = 0;
        for (int b = kBins - 1; b > 0; --b) {
          right.add(bins.box[a][b]);
          right_count += bins.count[a][b];
          right_cost[b] = right.half_area() * right_count;
        }
        Box left;
        std::uint32_t left_count = 0;
        for (int b = 0; b + 1 < kBins; ++b) {
          left.add(bins.box[a][b]);
          left_count += bins.count[a][b];
          if (left_count == 0 || left_count == count) continue;
          const float cost = left.half_area() * left_count + right_cost[b + 1];
          if (cost < best) {
            best = cost;
            best_axis = a;
            best_bin = b + 1;
          }
        }
      }
    }
    // Partition, gathering the bounds of both sides as it goes.
    std::uint32_t middle = begin;
    Box left_box, right_box, left_centres, right_centres;
    auto add = [&](const PrimRef& r, Box& b, Box& c) {
      b.lo = glm::min(b.lo, r.lo);
      b.hi = glm::max(b.hi, r.hi);
      c.add(r.centre2());
    };
    if (best_axis >= 0) {
      const int a = best_axis;
      const float lo = centres.lo[a], ka = k[a];
      auto goes_left = [&](const PrimRef& r) {
        return std::clamp(static_cast<int>((r.centre2()[a] - lo) * ka), 0, kBins - 1) < best_bin;
      };
      std::uint32_t i = begin, j = end;
      while (true) {
        while (i < j && goes_left(refs[i])) add(refs[i++], left_box, left_centres);
        while (i < j && !goes_left(refs[j - 1])) add(refs[--j], right_box, right_centres);
        if (i >= j) break;
        std::swap(refs[i], refs[j - 1]);
        add(refs[i++], left_box, left_centres);
        add(refs[--j], right_box, right_centres);
      }
      middle = i;
    }
    if (middle == begin || middle == end) {  // the median along the widest axis
      const int a = extent.x >= extent.y && extent.x >= extent.z ? 0 : extent.y >= extent.z ? 1 : 2;
      middle = begin + count / 2;
      std::nth_element(
          refs.begin() + begin, refs.begin() + middle, refs.begin() + end,
          [&](const PrimRef& x, const PrimRef& y) { return x.centre2()[a] < y.centre2()[a]; });
      left_box = right_box = left_centres = right_centres = Box{};
      for (std::uint32_t i = begin; i < middle; ++i) add(refs[i], left_box, left_centres);
      for (std::uint32_t i = middle; i < end; ++i) add(refs[i], right_box, right_centres);
    }
    const std::uint32_t left = next.fetch_add(2);
    n.first = left;
    n.count = 0;
    if (count >= kParallel)
      tbb::parallel_invoke(
          [&] { build(left, begin, middle, left_box, left_centres, level + 1); },
          [&] { build(left + 1, middle, end, right_box, right_centres, level + 1); });
    else {
      build(left, begin, middle, left_box, left_centres, level + 1);
      build(left + 1, middle, end, right_box, right_centres, level + 1);
    }
  }
};

Bvh::Bvh(std::span<const std::array<glm::dvec3, 3>> triangles) {
  const std::size_t n = triangles.size();
  if (n == 0) return;
  if (n >= std::numeric_limits<std::uint32_t>::max() / 2)
    throw std::length_error("Bvh: too many triangles");
  const std::size_t bytes = sizeof(Node) * 2 * n;
  nodes_.reset(static_cast<Node*>(bytes >= (std::size_t{4} << 20)
                                      ? meshing::huge_page_allocate(bytes)  // 2 MiB aligned
                                      : std::aligned_alloc(64, (bytes + 63) / 64 * 64)));
  if (!nodes_) throw std::bad_alloc();
  Builder builder(nodes_.get());
  // 1. Boxes, rounded outward to float.
  builder.refs.resize(n);
  tbb::parallel_for(std::size_t{0}, n, [&](std::size_t i) {
    Box b;
    for (const auto& p : triangles[i]) {
      b.add(glm::vec3(round_down(p.x), round_down(p.y), round_down(p.z)));
      b.add(glm::vec3(round_up(p.x), round_up(p.y), round_up(p.z)));
    }
    builder.refs[i] = {b.lo, static_cast<std::uint32_t>(i), b.hi, 0.0f};
  });
  Box box, centres;
  for (const PrimRef& r : builder.refs) {
    Box b;
    b.lo = r.lo;
    b.hi = r.hi;
    box.add(b);
    centres.add(r.centre2());
  }
  builder.build(0, 0, static_cast<std::uint32_t>(n), box, centres, 1);
  node_count_ = builder.next.load();
  depth_ = builder.depth.load();
  // 3. Triangles in leaf order.
  index_.resize(n);
  triangles_.resize(n);
  // (A gather from all over the input: the reads are prefetched a few
  // triangles ahead.)
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096), [&](const auto& r) {
    constexpr std::size_t kAhead = 8;
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      if (i + kAhead < r.end()) __builtin_prefetch(&triangles[builder.refs[i + kAhead].id]);
      index_[i] = builder.refs[i].id;
      triangles_[i] = triangles[index_[i]];
    }
  });
}

std::optional<RayHit> Bvh::intersect(const Ray& ray, RayStats& stats) const {
  if (node_count_ == 0) return std::nullopt;
  // The slab test's reciprocal direction (a zero component as a tiny one).
  glm::dvec3 inverse;
  for (int a = 0; a < 3; ++a) {
    const double d = ray.direction[a];
    inverse[a] = 1.0 / (d != 0.0 ? d : std::copysign(1e-300, d));
  }
  // The watertight test's shear: kz the dominant axis, kx and ky so that the
  // winding is kept.
  const glm::dvec3 ad = glm::abs(ray.direction);
  const int kz = ad.x >= ad.y && ad.x >= ad.z ? 0 : ad.y >= ad.z ? 1 : 2;
  int kx = (kz + 1) % 3, ky = (kx + 1) % 3;
  if (ray.direction[kz] < 0.0) std::swap(kx, ky);
  const double sx = ray.direction[kx] / ray.direction[kz];
  const double sy = ray.direction[ky] / ray.direction[kz];
  const double sz = 1.0 / ray.direction[kz];

  auto entry = [&](const Node& node, double limit) {
    double t0 = ray.t_min, t1 = limit;
    for (int a = 0; a < 3; ++a) {
      double ta = (node.lo[a] - ray.origin[a]) * inverse[a];
      double tb = (node.hi[a] - ray.origin[a]) * inverse[a];
      if (ta > tb) std::swap(ta, tb);
      t0 = ta > t0 ? ta : t0;
      t1 = tb < t1 ? tb : t1;
    }
    return t0 <= t1 ? t0 : std::numeric_limits<double>::infinity();
  };

  RayHit best{0, ray.t_max};
  bool found = false;
  std::uint32_t best_index = std::numeric_limits<std::uint32_t>::max();
  // The pushed nodes and their entry distances (left uninitialized: a ray
  // that clears 2 KiB of stack pays for it on every pixel).
  std::uint32_t stack_node[kStack];
  double stack_t[kStack];
  int top = 0;
  ++stats.nodes;
  if (entry(nodes_[0], best.t) == std::numeric_limits<double>::infinity()) return std::nullopt;
  std::uint32_t current = 0;
  while (true) {
    const Node& node = nodes_[current];
    if (node.count > 0) {
      for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
        ++stats.triangles;
        const auto& tri = triangles_[i];
        const glm::dvec3 a = tri[0] - ray.origin, b = tri[1] - ray.origin, c = tri[2] - ray.origin;
        const double ax = a[kx] - sx * a[kz], ay = a[ky] - sy * a[kz];
        const double bx = b[kx] - sx * b[kz], by = b[ky] - sy * b[kz];
        const double cx = c[kx] - sx * c[kz], cy = c[ky] - sy * c[kz];
        const double u = cx * by - cy * bx, v = ax * cy - ay * cx, w = bx * ay - by * ax;
        if ((u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0)) continue;
        const double det = u + v + w;
        if (det == 0.0) continue;
        const double t = (u * sz * a[kz] + v * sz * b[kz] + w * sz * c[kz]) / det;
        if (!(t >= ray.t_min && t <= best.t)) continue;
        const std::uint32_t index = index_[i];
        if (t == best.t && found && index >= best_index) continue;
        best = {index, t};
        best_index = index;
        found = true;
      }
    } else {
      const std::uint32_t l = node.first, r = node.first + 1;
      stats.nodes += 2;
      const double tl = entry(nodes_[l], best.t), tr = entry(nodes_[r], best.t);
      const double inf = std::numeric_limits<double>::infinity();
      if (tl != inf || tr != inf) {
        const bool left_first = tl <= tr;
        const std::uint32_t near = left_first ? l : r, far = left_first ? r : l;
        const double t_far = left_first ? tr : tl;
        if (t_far != inf) {
          stack_node[top] = far;
          stack_t[top++] = t_far;
        }
        current = near;
        continue;
      }
    }
    // The next pushed node that may still hold a nearer hit.
    while (top > 0 && stack_t[top - 1] > best.t) --top;
    if (top == 0) break;
    current = stack_node[--top];
  }
  if (!found) return std::nullopt;
  return best;
}

}  // namespace sightline::visibility
