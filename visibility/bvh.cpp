// A bounding volume hierarchy by the binned surface area heuristic (Wald,
// "On fast Construction of SAH-based Bounding Volume Hierarchies", 2007),
// with the watertight ray-triangle test of Woop, Benthin and Wald
// ("Watertight Ray/Triangle Intersection", JCGT 2013).
// Build:
//   1. Boxes (rounded outward to float) and centroids of the triangles.
//   2. Per node: bin the centroids into kBins slabs along each axis, sweep the
//      bins for the split with the least SAH cost A_L N_L + A_R N_R, and
//      partition; ranges that cannot be split by the bins (or nodes deeper than
//      kSahDepth) split at the median. Subtrees over many triangles build in
//      parallel.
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

#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

namespace sightline::visibility {

namespace {

constexpr int kBins = 16;
constexpr int kSahDepth = 48;        // deeper nodes split at the median: depth stays O(log n)
constexpr std::uint32_t kParallel = 4096;  // subtrees at least this large build in parallel
constexpr int kStack = 128;

float round_down(double x) {
  const float f = static_cast<float>(x);
  return static_cast<double>(f) <= x ? f : std::nextafter(f, -std::numeric_limits<float>::infinity());
}
float round_up(double x) {
  const float f = static_cast<float>(x);
  return static_cast<double>(f) >= x ? f : std::nextafter(f, std::numeric_limits<float>::infinity());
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

struct Bvh::Builder {
  meshing::BigVector<Box> boxes;
  meshing::BigVector<glm::vec3> centroids;
  meshing::BigVector<std::uint32_t> ids;
  meshing::BigVector<Node>& nodes;
  std::atomic<std::uint32_t> next{1};
  std::atomic<int> depth{0};

  explicit Builder(meshing::BigVector<Node>& nodes_) : nodes(nodes_) {}

  void build(std::uint32_t node, std::uint32_t begin, std::uint32_t end, int level) {
    Box box, centres;
    for (std::uint32_t i = begin; i < end; ++i) {
      box.add(boxes[ids[i]]);
      centres.add(centroids[ids[i]]);
    }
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
    // 2. The best binned split.
    std::uint32_t middle = begin;
    const glm::vec3 extent = centres.hi - centres.lo;
    if (level < kSahDepth) {
      float best = std::numeric_limits<float>::infinity();
      int best_axis = -1, best_bin = 0;
      for (int a = 0; a < 3; ++a) {
        if (!(extent[a] > 0.0f)) continue;
        const float k = kBins * (1.0f - 1e-6f) / extent[a];
        std::array<Box, kBins> bin_box;
        std::array<std::uint32_t, kBins> bin_count{};
        for (std::uint32_t i = begin; i < end; ++i) {
          const int b = std::min(kBins - 1, static_cast<int>((centroids[ids[i]][a] - centres.lo[a]) * k));
          bin_box[b].add(boxes[ids[i]]);
          ++bin_count[b];
        }
        std::array<float, kBins> right_cost{};
        Box right;
        std::uint32_t right_count = 0;
        for (int b = kBins - 1; b > 0; --b) {
          right.add(bin_box[b]);
          right_count += bin_count[b];
          right_cost[b] = right.half_area() * right_count;
        }
        Box left;
        std::uint32_t left_count = 0;
        for (int b = 0; b + 1 < kBins; ++b) {
          left.add(bin_box[b]);
          left_count += bin_count[b];
          if (left_count == 0 || left_count == count) continue;
          const float cost = left.half_area() * left_count + right_cost[b + 1];
          if (cost < best) {
            best = cost;
            best_axis = a;
            best_bin = b + 1;
          }
        }
      }
      if (best_axis >= 0) {
        const int a = best_axis;
        const float k = kBins * (1.0f - 1e-6f) / extent[a];
        middle = static_cast<std::uint32_t>(
            std::partition(ids.begin() + begin, ids.begin() + end,
                           [&](std::uint32_t id) {
                             return std::min(kBins - 1, static_cast<int>((centroids[id][a] -
                                                                           centres.lo[a]) *
                                                                          k)) < best_bin;
                           }) -
            ids.begin());
      }
    }
    if (middle == begin || middle == end) {  // the median along the widest axis
      const int a = extent.x >= extent.y && extent.x >= extent.z ? 0 : extent.y >= extent.z ? 1 : 2;
      middle = begin + count / 2;
      std::nth_element(ids.begin() + begin, ids.begin() + middle, ids.begin() + end,
                       [&](std::uint32_t x, std::uint32_t y) {
                         return centroids[x][a] < centroids[y][a];
                       });
    }
    const std::uint32_t left = next.fetch_add(2);
    n.first = left;
    n.count = 0;
    if (count >= kParallel)
      tbb::parallel_invoke([&] { build(left, begin, middle, level + 1); },
                           [&] { build(left + 1, middle, end, level + 1); });
    else {
      build(left, begin, middle, level + 1);
      build(left + 1, middle, end, level + 1);
    }
  }
};

Bvh::Bvh(std::span<const std::array<glm::dvec3, 3>> triangles) {
  const std::size_t n = triangles.size();
  if (n == 0) return;
  if (n >= std::numeric_limits<std::uint32_t>::max() / 2)
    throw std::length_error("Bvh: too many triangles");
  nodes_.resize(2 * n - 1);
  Builder builder(nodes_);
  // 1. Boxes and centroids.
  builder.boxes.resize(n);
  builder.centroids.resize(n);
  builder.ids.resize(n);
  tbb::parallel_for(std::size_t{0}, n, [&](std::size_t i) {
    Box b;
    glm::dvec3 sum(0.0);
    for (const auto& p : triangles[i]) {
      b.add(glm::vec3(round_down(p.x), round_down(p.y), round_down(p.z)));
      b.add(glm::vec3(round_up(p.x), round_up(p.y), round_up(p.z)));
      sum += p;
    }
    builder.boxes[i] = b;
    builder.centroids[i] = glm::vec3(sum / 3.0);
    builder.ids[i] = static_cast<std::uint32_t>(i);
  });
  builder.build(0, 0, static_cast<std::uint32_t>(n), 1);
  nodes_.resize(builder.next.load());
  depth_ = builder.depth.load();
  // 3. Triangles in leaf order.
  index_ = std::move(builder.ids);
  triangles_.resize(n);
  tbb::parallel_for(std::size_t{0}, n, [&](std::size_t i) { triangles_[i] = triangles[index_[i]]; });
}

std::optional<RayHit> Bvh::intersect(const Ray& ray, RayStats& stats) const {
  if (nodes_.empty()) return std::nullopt;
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
  std::array<std::pair<std::uint32_t, double>, kStack> stack;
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
        const glm::dvec3 a = tri[0] - ray.origin, b = tri[1] - ray.origin,
                         c = tri[2] - ray.origin;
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
        if (t_far != inf) stack[top++] = {far, t_far};
        current = near;
        continue;
      }
    }
    // The next pushed node that may still hold a nearer hit.
    while (top > 0 && stack[top - 1].second > best.t) --top;
    if (top == 0) break;
    current = stack[--top].first;
  }
  if (!found) return std::nullopt;
  return best;
}

}  // namespace sightline::visibility
