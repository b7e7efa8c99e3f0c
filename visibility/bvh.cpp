// A bounding volume hierarchy by the binned surface area heuristic (Wald,
// "On fast Construction of SAH-based Bounding Volume Hierarchies", 2007),
// four children to a node (Wald, Benthin and Boulos, "Getting Rid of Packets:
// Efficient SIMD Single-Ray Traversal using Multi-branching BVHs", 2008),
// with the watertight ray-triangle test of Woop, Benthin and Wald
// ("Watertight Ray/Triangle Intersection", JCGT 2013).
// Build:
//   1. A reference per triangle: its box, rounded outward to float, and index.
//   2. Per binary split: bin the box centres into kBins slabs along each axis
//      (in parallel for large ranges), sweep the bins for the split with the
//      least SAH cost A_L N_L + A_R N_R, and partition the references,
//      gathering each side's bounds; ranges that the bins cannot split (or
//      deeper than kSahDepth splits) split at the median.
//   3. Per node: split its range, then the child with the largest box, until
//      it has four children (or none is larger than a leaf); the children
//      that are not leaves become nodes in turn, in parallel when large.
//   4. Per leaf, a record of its triangles in the order of the references:
//      their input indices, and their corners as numbers into the leaf's
//      distinct corners, which follow (equal bit for bit being one). Per
//      node whose children are all leaves, where their records lie.
// Query:
//   5. Front to back: the four boxes of a node are tested at once; the
//      nearest child entered is visited first, the others are pushed with
//      their entry distances, nearest on top, and skipped when a hit nearer
//      than that has been found. A query for any hit (occluded) takes the
//      children in their order: most shadow rays meet nothing and so walk
//      every box they enter whatever the order. A child entered is asked
//      for at once, and, when it is a node of leaves, so are its leaves'
//      records: the walk need not wait for the node to ask for them, the
//      last step of the chain of misses down. In a leaf, each distinct
//      corner is taken into the ray's frame once, and each triangle's test
//      reads its three from there.
#include "visibility/bvh.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstring>
#include <limits>
#include <tuple>
#include <utility>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

namespace sightline::visibility {

namespace {

constexpr int kBins = 16;
constexpr int kSahDepth = 48;  // ranges split this often split at the median: depth stays O(log n)
constexpr std::uint32_t kParallel = 4096;     // subtrees at least this large build in parallel
constexpr int kStack = 256;                   // 3 pushes per level of a tree at most 80 deep
constexpr std::uint32_t kAllAxes = 1u << 12;  // nodes this large are binned along all three axes

// The float after f (f not NaN, not +infinity), by its bits: inline, where
// std::nextafter is a call (and a ray rounds several numbers).
float float_up(float f) {
  if (f == 0.0f) return std::numeric_limits<float>::denorm_min();
  const auto u = std::bit_cast<std::uint32_t>(f);
  return std::bit_cast<float>(f > 0.0f ? u + 1 : u - 1);
}
float round_down(double x) {
  const float f = static_cast<float>(x);
  return static_cast<double>(f) <= x ? f : -float_up(-f);
}
float round_up(double x) {
  const float f = static_cast<float>(x);
  return static_cast<double>(f) >= x ? f : float_up(f);
}
// A float at least x and one at most x, within two units in the last place,
// without a branch (a ray makes several, and which way x rounds is a coin
// toss): x rounded, moved by at least one unit (2^-23 of its magnitude and
// twice the smallest float). For an x beyond the floats' range: an infinity
// or NaN, which the slab tests take as no bound.
float above(double x) {
  const float f = static_cast<float>(x);
  return f + (std::abs(f) * 0x1p-23f + 2.0f * std::numeric_limits<float>::denorm_min());
}
float below(double x) {
  const float f = static_cast<float>(x);
  return f - (std::abs(f) * 0x1p-23f + 2.0f * std::numeric_limits<float>::denorm_min());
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
  Box box() const { return {lo, hi}; }
};

// The bins of one node along one axis.
struct AxisBins {
  std::array<Box, kBins> box;
  std::array<std::uint32_t, kBins> count{};
  void add(const PrimRef& r, int b) {
    box[b].add(r.box());
    ++count[b];
  }
  void merge(const AxisBins& o) {
    for (int b = 0; b < kBins; ++b) {
      box[b].add(o.box[b]);
      count[b] += o.count[b];
    }
  }
};

// The bins of one node along the three axes.
struct Bins {
  std::array<AxisBins, 3> axis;
  void merge(const Bins& o) {
    for (int a = 0; a < 3; ++a) axis[a].merge(o.axis[a]);
  }
};

// The slab of a reference's centre along axis a: lo and k map the node's
// doubled centres onto [0, kBins).
int slab(const PrimRef& r, int a, float lo, float k) {
  return std::clamp(static_cast<int>((r.lo[a] + r.hi[a] - lo) * k), 0, kBins - 1);
}

// The cheapest split of a node of `count` references among the bins along
// one axis: updates best (the SAH cost A_L N_L + A_R N_R) and best_bin (the
// first bin of the right side) when a cheaper one is found.
bool sweep(const AxisBins& bins, std::uint32_t count, float& best, int& best_bin) {
  std::array<float, kBins> right_cost{};
  Box right;
  std::uint32_t right_count = 0;
  for (int b = kBins - 1; b > 0; --b) {
    right.add(bins.box[b]);
    right_count += bins.count[b];
    right_cost[b] = right.half_area() * right_count;
  }
  bool found = false;
  Box left;
  std::uint32_t left_count = 0;
  for (int b = 0; b + 1 < kBins; ++b) {
    left.add(bins.box[b]);
    left_count += bins.count[b];
    if (left_count == 0 || left_count == count) continue;
    const float cost = left.half_area() * left_count + right_cost[b + 1];
    if (cost < best) {
      best = cost;
      best_bin = b + 1;
      found = true;
    }
  }
  return found;
}

struct Bvh::Builder {
  core::BigBuffer<PrimRef> refs;
  core::BigVector<std::uint8_t>
      leaf_size;  // per reference: the triangles of the leaf it starts, or 0
  Node* nodes;
  // Nodes in the order they are made: depth first, so that a node's first
  // child that is a node follows it.
  std::atomic<std::uint32_t> next{0};
  std::atomic<int> depth{0};

  explicit Builder(Node* nodes_) : nodes(nodes_) {}

  // Bins refs[begin, end) along the three axes in one pass. Even and odd
  // references go to separate bins (merged at the end), so that neighbours,
  // which often fall in one bin, do not wait on each other's updates.
  Bins bin_all(std::uint32_t begin, std::uint32_t end, const glm::vec3& lo,
               const glm::vec3& k) const {
    Bins even, odd;
    std::uint32_t i = begin;
    for (; i + 1 < end; i += 2) {
      const PrimRef &r = refs[i], &s = refs[i + 1];
      for (int a = 0; a < 3; ++a) {
        even.axis[a].add(r, slab(r, a, lo[a], k[a]));
        odd.axis[a].add(s, slab(s, a, lo[a], k[a]));
      }
    }
    if (i < end)
      for (int a = 0; a < 3; ++a) even.axis[a].add(refs[i], slab(refs[i], a, lo[a], k[a]));
    even.merge(odd);
    return even;
  }

  // Bins refs[begin, end) along axis a alone (even and odd apart, as above).
  AxisBins bin_one(std::uint32_t begin, std::uint32_t end, int a, float lo, float k) const {
    AxisBins even, odd;
    std::uint32_t i = begin;
    for (; i + 1 < end; i += 2) {
      even.add(refs[i], slab(refs[i], a, lo, k));
      odd.add(refs[i + 1], slab(refs[i + 1], a, lo, k));
    }
    if (i < end) even.add(refs[i], slab(refs[i], a, lo, k));
    even.merge(odd);
    return even;
  }

  // A range of references: refs[begin, end), the union of their boxes, the
  // bounds of their doubled centres, and how many binary splits made it.
  struct Range {
    std::uint32_t begin, end;
    Box box, centres;
    int level;
    std::uint32_t count() const { return end - begin; }
  };

  // 2. Splits a range in two by the binned SAH, or at the median.
  std::pair<Range, Range> split(const Range& range) {
    const std::uint32_t begin = range.begin, end = range.end;
    const Box& centres = range.centres;
    const int level = range.level;
    const std::uint32_t count = end - begin;
    // Bin and sweep: large ranges along the three axes (in parallel when
    // very large), small ones along the widest axis of their centres.
    const glm::vec3 extent = centres.hi - centres.lo;
    const int widest = extent.x >= extent.y && extent.x >= extent.z ? 0
                       : extent.y >= extent.z                       ? 1
                                                                    : 2;
    glm::vec3 k(0.0f);
    for (int a = 0; a < 3; ++a)
      if (extent[a] > 0.0f) k[a] = kBins * (1.0f - 1e-6f) / extent[a];
    int best_axis = -1, best_bin = 0;
    float best = std::numeric_limits<float>::infinity();
    if (level >= kSahDepth) {
      // the median below
    } else if (count >= kAllAxes) {
      const Bins bins = count < kParallel * 16
                            ? bin_all(begin, end, centres.lo, k)
                            : tbb::parallel_reduce(
                                  tbb::blocked_range<std::uint32_t>(begin, end, kParallel), Bins{},
                                  [&](const tbb::blocked_range<std::uint32_t>& r, Bins local) {
                                    local.merge(bin_all(r.begin(), r.end(), centres.lo, k));
                                    return local;
                                  },
                                  [](Bins x, const Bins& y) {
                                    x.merge(y);
                                    return x;
                                  });
      for (int a = 0; a < 3; ++a)
        if (k[a] != 0.0f && sweep(bins.axis[a], count, best, best_bin)) best_axis = a;
    } else if (k[widest] != 0.0f) {
      const AxisBins bins = bin_one(begin, end, widest, centres.lo[widest], k[widest]);
      if (sweep(bins, count, best, best_bin)) best_axis = widest;
    }
    // Partition, gathering the bounds of both sides as it goes.
    Range left{begin, begin, {}, {}, level + 1}, right{begin, end, {}, {}, level + 1};
    auto add = [&](const PrimRef& r, Range& side) {
      side.box.add(r.box());
      side.centres.add(r.centre2());
    };
    std::uint32_t middle = begin;
    if (best_axis >= 0) {
      const int a = best_axis;
      const float lo = centres.lo[a], ka = k[a];
      auto goes_left = [&](const PrimRef& r) { return slab(r, a, lo, ka) < best_bin; };
      std::uint32_t i = begin, j = end;
      PrimRef* r = refs.data();
      while (true) {
        while (i < j && goes_left(r[i])) add(r[i++], left);
        while (i < j && !goes_left(r[j - 1])) add(r[--j], right);
        if (i >= j) break;
        std::swap(r[i], r[j - 1]);
        add(r[i++], left);
        add(r[--j], right);
      }
      middle = i;
    }
    if (middle == begin || middle == end) {  // the median along the widest axis
      const int a = widest;
      middle = begin + count / 2;
      PrimRef* r = refs.data();
      std::nth_element(r + begin, r + middle, r + end, [&](const PrimRef& x, const PrimRef& y) {
        return x.centre2()[a] < y.centre2()[a];
      });
      left = {begin, begin, {}, {}, level + 1};
      right = {begin, end, {}, {}, level + 1};
      for (std::uint32_t i = begin; i < middle; ++i) add(r[i], left);
      for (std::uint32_t i = middle; i < end; ++i) add(r[i], right);
    }
    left.end = right.begin = middle;
    return {left, right};
  }

  // 3. Builds the subtree over a range into `slot`, at depth `level`: a leaf
  // when the range is small, else a node whose children come from splitting
  // the range and then, again and again, the child with the largest box (a
  // binary SAH tree collapsed as it is built).
  void build(Child& slot, const Range& range, int level) {
    if (range.count() <= kLeafSize) {
      slot = {range.begin, range.count()};
      leaf_size[range.begin] = static_cast<std::uint8_t>(range.count());
      int d = depth.load();
      while (level > d && !depth.compare_exchange_weak(d, level)) {
      }
      return;
    }
    std::array<Range, kWidth> children;
    children[0] = range;
    int m = 1;
    while (m < kWidth) {
      int largest = -1;
      float area = -1.0f;
      for (int c = 0; c < m; ++c)
        if (children[c].count() > kLeafSize && children[c].box.half_area() > area) {
          largest = c;
          area = children[c].box.half_area();
        }
      if (largest < 0) break;
      std::tie(children[largest], children[m]) = split(children[largest]);
      ++m;
    }
    const std::uint32_t index = next.fetch_add(1);
    slot = {index, 0};
    Node& n = nodes[index];
    for (int c = 0; c < kWidth; ++c) {
      const Box b = c < m ? children[c].box : Box{};  // an empty box: no ray enters it
      for (int a = 0; a < 3; ++a) {
        n.bounds[a][c] = b.lo[a];
        n.bounds[3 + a][c] = b.hi[a];
      }
      n.child[c] = {0, 0};
    }
    if (range.count() >= kParallel)
      tbb::parallel_for(0, m, [&](int c) { build(n.child[c], children[c], level + 1); });
    else
      for (int c = 0; c < m; ++c) build(n.child[c], children[c], level + 1);
  }
};

Bvh::Bvh(std::span<const std::array<glm::dvec3, 3>> triangles) {
  const std::size_t n = triangles.size();
  if (n == 0) return;
  if (n >= std::numeric_limits<std::uint32_t>::max() / 2)
    throw std::length_error("Bvh: too many triangles");
  const std::size_t bytes = sizeof(Node) * n;  // a node has at least two children
  nodes_.reset(static_cast<Node*>(bytes >= (std::size_t{4} << 20)
                                      ? core::huge_page_allocate(bytes)  // 2 MiB aligned
                                      : std::aligned_alloc(64, bytes)));
  if (!nodes_) throw std::bad_alloc();
  Builder builder(nodes_.get());
  builder.leaf_size.resize(n);
  // 1. Boxes, rounded outward to float, and the bounds of all of them and of
  // their centres.
  builder.refs.resize(n);
  struct Bounds {
    Box box, centres;
  };
  const Bounds all = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, n, 4096), Bounds{},
      [&](const tbb::blocked_range<std::size_t>& r, Bounds local) {
        for (std::size_t i = r.begin(); i < r.end(); ++i) {
          Box b;
          for (const auto& p : triangles[i]) {
            b.add(glm::vec3(round_down(p.x), round_down(p.y), round_down(p.z)));
            b.add(glm::vec3(round_up(p.x), round_up(p.y), round_up(p.z)));
          }
          // A corner that is not finite: no ray meets the triangle, which may
          // then lie anywhere; at the origin its box orders like the others
          // (a NaN centre would break the median's ordering).
          bool finite = true;
          for (int a = 0; a < 3; ++a)
            finite = finite && std::isfinite(b.lo[a]) && std::isfinite(b.hi[a]);
          if (!finite) b.lo = b.hi = glm::vec3(0.0f);
          builder.refs[i] = {b.lo, static_cast<std::uint32_t>(i), b.hi, 0.0f};
          local.box.add(b);
          local.centres.add(b.lo + b.hi);
        }
        return local;
      },
      [](Bounds x, const Bounds& y) {
        x.box.add(y.box);
        x.centres.add(y.centres);
        return x;
      });
  for (int a = 0; a < 3; ++a) {
    root_bounds_[a] = all.box.lo[a];
    root_bounds_[3 + a] = all.box.hi[a];
  }
  builder.build(root_, {0, static_cast<std::uint32_t>(n), all.box, all.centres, 0}, 1);
  node_count_ = builder.next.load();
  depth_ = builder.depth.load();
  // 4. The leaves' records, in the order of the references.
  triangle_count_ = n;
  write_leaves(builder, triangles);
}

void Bvh::write_leaves(Builder& builder, std::span<const std::array<glm::dvec3, 3>> triangles) {
  const std::size_t n = triangles.size();
  const auto& refs = builder.refs;
  const auto& leaf_size = builder.leaf_size;
  // a. Each leaf's record, at a slot as large as any record of as many
  // triangles can be: its triangles gathered from all over the input (the
  // reads prefetched a few triangles ahead), its corners numbered in the
  // order met, equal bit for bit being one.
  constexpr std::size_t kSlot = 11;  // words per triangle: record_words(k, 3 k) <= 11 k
  static_assert([] {
    for (std::uint32_t k = 1; k <= kLeafSize; ++k)
      if (record_words(k, 3 * k) > kSlot * k) return false;
    return true;
  }());
  static_assert(kWidth * kSlot * kLeafSize < (1 << 16));  // a node's records' words, in 16 bits
  core::BigBuffer<double> staged(n * kSlot);
  core::BigBuffer<std::uint32_t> words(n);    // per first reference of a leaf: its record's words
  core::BigBuffer<std::uint8_t> distinct(n);  // ... and its distinct corners
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096), [&](const auto& r) {
    constexpr std::size_t kAhead = 8;
    for (std::size_t begin = r.begin(); begin < r.end(); ++begin) {
      const std::uint32_t count = leaf_size[begin];
      if (count == 0) continue;
      for (std::size_t i = begin; i < begin + count; ++i)
        if (i + kAhead < n) __builtin_prefetch(&triangles[refs[i + kAhead].id]);
      double* record = staged.data() + begin * kSlot;
      unsigned char corner[3 * kLeafSize];
      double* corners = record + index_words(count) + corner_words(count);
      std::uint32_t m = 0;  // distinct corners so far
      for (std::uint32_t k = 0; k < count; ++k) {
        const std::uint32_t id = refs[begin + k].id;
        std::memcpy(reinterpret_cast<char*>(record) + 4 * k, &id, 4);
        for (int j = 0; j < 3; ++j) {
          const double p[3] = {triangles[id][j].x, triangles[id][j].y, triangles[id][j].z};
          std::uint32_t q = 0;
          while (q < m && std::memcmp(corners + 3 * q, p, sizeof p) != 0) ++q;
          if (q == m) std::memcpy(corners + 3 * m++, p, sizeof p);
          corner[3 * k + j] = static_cast<unsigned char>(q);
        }
      }
      std::memcpy(record + index_words(count), corner, 3 * count);
      words[begin] = static_cast<std::uint32_t>(record_words(count, m));
      distinct[begin] = static_cast<std::uint8_t>(m);
    }
  });
  // b. The records' places: a prefix sum of their sizes, in 8-byte words
  // addressed by 32 bits.
  std::size_t total = 0;
  for (std::size_t begin = 0; begin < n; ++begin) {
    if (leaf_size[begin] == 0) continue;
    const std::size_t size = words[begin];
    words[begin] = static_cast<std::uint32_t>(total);
    total += size;
  }
  if (total > std::numeric_limits<std::uint32_t>::max())
    throw std::length_error("Bvh: too many triangles");
  // c. The records moved together, and the leaves pointed at them.
  leaves_.resize(total);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096), [&](const auto& r) {
    for (std::size_t begin = r.begin(); begin < r.end(); ++begin)
      if (const std::uint32_t count = leaf_size[begin])
        std::memcpy(leaves_.data() + words[begin], staged.data() + begin * kSlot,
                    record_words(count, distinct[begin]) * sizeof(double));
  });
  auto point = [&](Child& leaf) {
    const std::uint32_t begin = leaf.first;
    leaf = {words[begin], leaf.count | std::uint32_t(distinct[begin]) << 8};
  };
  if (root_.count > 0) point(root_);
  records_below_.resize(node_count_);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, node_count_, 1024), [&](const auto& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      Node& node = nodes_[i];
      // d. Where the node's leaves' records lie when all its children are
      // leaves (a node's leaves are a run of the references, so their
      // records are one run of words).
      std::uint64_t begin = std::numeric_limits<std::uint64_t>::max(), end = 0;
      bool all_leaves = true;
      for (int c = 0; c < kWidth; ++c) {
        Child& child = node.child[c];
        if (child.count == 0) {  // a node, or a missing child (an empty box)
          all_leaves = all_leaves && !(node.bounds[0][c] <= node.bounds[3][c]);
          continue;
        }
        point(child);
        begin = std::min<std::uint64_t>(begin, child.first);
        end = std::max<std::uint64_t>(
            end, child.first + record_words(child.triangles(), child.corners()));
      }
      records_below_[i] = all_leaves ? begin << 16 | (end - begin) : 0;
    }
  });
}

Bvh::SahCost Bvh::sah_cost() const {
  SahCost cost;
  if (triangle_count_ == 0) return cost;
  auto area = [](const std::array<float, 6>& b) {
    return double(Box{{b[0], b[1], b[2]}, {b[3], b[4], b[5]}}.half_area());
  };
  const double root = area(root_bounds_);
  // (A flat or point-like scene: every box that rays meet counts 1.)
  auto weight = [&](const std::array<float, 6>& b) { return root > 0.0 ? area(b) / root : 1.0; };
  struct Item {
    Child child;
    double weight;
  };
  std::vector<Item> todo{{root_, 1.0}};
  while (!todo.empty()) {
    const Item item = todo.back();
    todo.pop_back();
    if (item.child.count > 0) {
      cost.triangles += item.weight * item.child.triangles();
      continue;
    }
    cost.nodes += item.weight;
    const Node& node = nodes_[item.child.first];
    for (int c = 0; c < kWidth; ++c) {
      const std::array<float, 6> b{node.bounds[0][c], node.bounds[1][c], node.bounds[2][c],
                                   node.bounds[3][c], node.bounds[4][c], node.bounds[5][c]};
      if (b[0] <= b[3]) todo.push_back({node.child[c], weight(b)});  // not a missing child
    }
  }
  return cost;
}

namespace {

// Four floats: the lanes of the slab tests of a node's four children at
// once (GCC and Clang vector extensions: SSE on x86-64, NEON on ARM, scalar
// code elsewhere).
using Float4 = float __attribute__((vector_size(16)));
using Int4 = std::int32_t __attribute__((vector_size(16)));

}  // namespace

std::optional<RayHit> Bvh::intersect(const Ray& ray, RayStats& stats) const {
  return traverse<false>(ray, stats);
}

bool Bvh::occluded(const Ray& ray, RayStats& stats) const {
  return traverse<true>(ray, stats).has_value();
}

// One ray's walk: what is made for the ray before the walk, its slab tests
// and triangle tests, and its nearest hit so far.
struct Bvh::Walk {
  // The nodes' slab tests in single precision, made conservative (after Ize,
  // "Robust BVH Ray Traversal", JCGT 2013): the origin rounded toward the
  // side that makes each entry distance no later and each exit no earlier
  // than exact arithmetic would, and the exits (and the nearest hit's
  // distance they are held to) grown by more than the relative error of the
  // subtraction, the reciprocal's rounding and the product (3 roundings:
  // 4 gamma_3 < 16 FLT_EPSILON), and by the smallest floats against a
  // product that underflows. A ray that meets a box therefore never misses
  // it; a box it misses by less than that is entered, and only costs.
  static constexpr float kGrow = 1.0f + 16.0f * std::numeric_limits<float>::epsilon();
  static constexpr float kTiny = 4.0f * std::numeric_limits<float>::denorm_min();

  const Bvh& bvh;
  glm::dvec3 origin;
  double t_min;
  std::array<int, 3> near_plane, far_plane;
  int kx, ky, kz;
  double sx, sy, sz;
  std::array<float, 3> inverse_f, origin_near, origin_far;
  float t_min_f;
  RayHit best;
  float best_f;
  bool found = false;
  std::uint64_t node_tests = 1, triangle_tests = 0;  // the root's box counted

  static float grown(double t) { return above(t) * kGrow + kTiny; }

  explicit Walk(const Bvh& tree) : bvh(tree) {}

  // Makes what the walk needs for the ray; false when it misses the root's
  // box (or the tree is empty).
  bool start(const Ray& ray) {
    if (bvh.triangle_count_ == 0) {
      node_tests = 0;
      return false;
    }
    // The slab tests: the reciprocal direction (infinite for a zero
    // component) and, per axis, which of a box's planes the ray meets first
    // (from the direction's sign, so that the choice need not wait for the
    // division). A ray parallel to a slab gets distances that are infinities
    // of the right signs, or NaN where its origin lies on a plane, which the
    // comparisons pass over as a slab without bounds.
    glm::dvec3 inverse;
    for (int a = 0; a < 3; ++a) {
      const double d = ray.direction[a];
      inverse[a] = 1.0 / d;
      near_plane[a] = std::signbit(d) ? 3 + a : a;
      far_plane[a] = std::signbit(d) ? a : 3 + a;
    }
    // The root's box, before anything else is made for the ray (many rays
    // miss the whole scene), in double: the exit grown by more than three
    // roundings' relative error, as below.
    {
      constexpr double kGrowRoot = 1.0 + 16.0 * std::numeric_limits<double>::epsilon();
      double t0 = ray.t_min, t1 = ray.t_max;
      for (int a = 0; a < 3; ++a) {
        t0 = std::max(t0, (bvh.root_bounds_[near_plane[a]] - ray.origin[a]) * inverse[a]);
        t1 = std::min(t1, (bvh.root_bounds_[far_plane[a]] - ray.origin[a]) * inverse[a]);
      }
      if (!(t0 <= t1 * kGrowRoot + std::numeric_limits<double>::denorm_min())) return false;
    }
    origin = ray.origin;
    t_min = ray.t_min;
    // The watertight test's shear: kz the dominant axis, kx and ky so that
    // the winding is kept.
    const glm::dvec3 ad = glm::abs(ray.direction);
    kz = ad.x >= ad.y && ad.x >= ad.z ? 0 : ad.y >= ad.z ? 1 : 2;
    kx = (kz + 1) % 3;
    ky = (kx + 1) % 3;
    if (ray.direction[kz] < 0.0) std::swap(kx, ky);
    sx = ray.direction[kx] / ray.direction[kz];
    sy = ray.direction[ky] / ray.direction[kz];
    sz = inverse[kz];  // 1 / direction[kz], which is not zero
    for (int a = 0; a < 3; ++a) {
      inverse_f[a] = static_cast<float>(inverse[a]);
      const bool negative = std::signbit(ray.direction[a]);
      const float up = above(ray.origin[a]), down = below(ray.origin[a]);
      origin_near[a] = negative ? down : up;
      origin_far[a] = negative ? up : down;
    }
    t_min_f = below(ray.t_min);
    best = {0, ray.t_max};
    best_f = grown(ray.t_max);
    return true;
  }

  // 5. The entry and exit distances of a node's four children, at once.
  void slabs(const Node& node, std::array<float, kWidth>& t0, std::array<float, kWidth>& t1) {
    Float4 n0, n1;
    slabs(node, n0, n1);
    std::memcpy(t0.data(), &n0, sizeof n0);
    std::memcpy(t1.data(), &n1, sizeof n1);
  }
  void slabs(const Node& node, Float4& n0, Float4& n1) {
    node_tests += kWidth;
    n0 = Float4{t_min_f, t_min_f, t_min_f, t_min_f};
    n1 = Float4{best_f, best_f, best_f, best_f};
    for (int a = 0; a < 3; ++a) {
      Float4 lo, hi;
      std::memcpy(&lo, node.bounds[near_plane[a]], sizeof lo);
      std::memcpy(&hi, node.bounds[far_plane[a]], sizeof hi);
      const Float4 ta = (lo - origin_near[a]) * inverse_f[a];
      const Float4 tb = (hi - origin_far[a]) * inverse_f[a] * kGrow;
      n0 = ta > n0 ? ta : n0;
      n1 = tb < n1 ? tb : n1;
    }
    n1 += kTiny;
  }

  // A leaf's triangles: its distinct corners relative to the origin and
  // sheared, then its triangles from them. True when an any-hit query is
  // answered.
  template <bool kAnyHit>
  bool test_leaf(const Child& leaf) {
    const std::uint32_t count = leaf.triangles(), corners = leaf.corners();
    const double* record = bvh.leaves_.data() + leaf.first;
    const auto* corner = reinterpret_cast<const unsigned char*>(record + index_words(count));
    const double* p = record + index_words(count) + corner_words(count);
    double qx[3 * kLeafSize], qy[3 * kLeafSize], qz[3 * kLeafSize];
    for (std::uint32_t j = 0; j < corners; ++j, p += 3) {
      const double a[3] = {p[0] - origin.x, p[1] - origin.y, p[2] - origin.z};
      qx[j] = a[kx] - sx * a[kz];
      qy[j] = a[ky] - sy * a[kz];
      qz[j] = a[kz];
    }
    triangle_tests += count;
    for (std::uint32_t k = 0; k < count; ++k, corner += 3) {
      const unsigned ia = corner[0], ib = corner[1], ic = corner[2];
      const double ax = qx[ia], ay = qy[ia], bx = qx[ib], by = qy[ib], cx = qx[ic], cy = qy[ic];
      const double u = cx * by - cy * bx, v = ax * cy - ay * cx, w = bx * ay - by * ax;
      if ((u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0)) continue;
      const double det = u + v + w;
      if (det == 0.0) continue;
      const double t = (u * sz * qz[ia] + v * sz * qz[ib] + w * sz * qz[ic]) / det;
      if (!(t >= t_min && t <= best.t)) continue;
      std::uint32_t index;
      std::memcpy(&index, reinterpret_cast<const char*>(record) + 4 * k, 4);
      if (t == best.t && found && index >= best.triangle) continue;
      best = {index, t};
      best_f = grown(t);
      found = true;
      if constexpr (kAnyHit) return true;
    }
    return false;
  }

  std::optional<RayHit> result(RayStats& stats) const {
    stats.nodes += node_tests;
    stats.triangles += triangle_tests;
    if (!found) return std::nullopt;
    return best;
  }
};

namespace {

// Asks for every line of bytes [p, p + size), size > 0.
[[gnu::always_inline]] inline void prefetch_bytes(const void* p, std::size_t size) {
  const char* q = static_cast<const char*>(p);
  for (std::size_t line = 0; line < size; line += 64) __builtin_prefetch(q + line);
  __builtin_prefetch(q + size - 1);
}

}  // namespace

// What a child leads to, asked for as soon as the child is met, since the
// walk down is a chain of cache misses. (These are inlined by force: GCC
// left them as calls, across which the walk's loop must keep its vector
// registers in memory; as calls they cost the 8.4M-triangle trace 14%.)
[[gnu::always_inline]] inline void Bvh::prefetch(const Child& child) const {
  if (child.count > 0)
    prefetch_bytes(leaves_.data() + child.first,
                   8 * record_words(child.triangles(), child.corners()));
  else
    for (std::size_t line = 0; line < sizeof(Node); line += 64)
      __builtin_prefetch(reinterpret_cast<const char*>(&nodes_[child.first]) + line);
}

// For a child entered that is a node of leaves: their records, asked for
// beside the node's lines (what the node would ask for once it arrives).
[[gnu::always_inline]] inline void Bvh::prefetch_records_below(const Child& child) const {
  if (child.count > 0) return;
  if (const std::uint64_t below = records_below_[child.first])
    prefetch_bytes(leaves_.data() + (below >> 16), 8 * (below & 0xffff));
}

template <bool kAnyHit>
std::optional<RayHit> Bvh::traverse(const Ray& ray, RayStats& stats) const {
  Walk walk(*this);
  if (!walk.start(ray)) return walk.result(stats);
  // The pushed children and their entry distances (left uninitialized: a
  // ray that clears 4 KiB of stack pays for it on every pixel).
  Child stack_child[kStack];
  float stack_t[kStack];
  int top = 0;
  Child current = root_;
  while (true) {
    if (current.count > 0) {
      if (walk.test_leaf<kAnyHit>(current)) return walk.result(stats);
    } else {
      const Node& node = nodes_[current.first];
      alignas(16) std::array<float, kWidth> t0, t1;
      walk.slabs(node, t0, t1);
      // The children entered, nearest first.
      int entered = 0;
      std::array<int, kWidth> order;
      std::array<float, kWidth> t;
      for (int c = 0; c < kWidth; ++c) {
        if (!(t0[c] <= t1[c])) continue;
        prefetch(node.child[c]);
        prefetch_records_below(node.child[c]);
        int k = entered++;
        for (; !kAnyHit && k > 0 && t[k - 1] > t0[c]; --k) {
          t[k] = t[k - 1];
          order[k] = order[k - 1];
        }
        t[k] = t0[c];
        order[k] = c;
      }
      if (entered > 0) {
        for (int k = entered - 1; k > 0; --k) {
          assert(top < kStack);
          stack_child[top] = node.child[order[k]];
          stack_t[top++] = t[k];
        }
        current = node.child[order[0]];
        continue;
      }
    }
    // The next pushed child that may still hold a nearer hit.
    while (!kAnyHit && top > 0 && stack_t[top - 1] > walk.best_f) --top;
    if (top == 0) break;
    current = stack_child[--top];
  }
  return walk.result(stats);
}

void Bvh::intersect(std::span<const Ray> rays, std::span<std::optional<RayHit>> hits,
                    RayStats& stats) const {
  if (rays.size() != hits.size()) throw std::invalid_argument("Bvh::intersect: sizes differ");
  traverse_packets<false>(rays, stats,
                          [&](std::size_t r, const std::optional<RayHit>& hit) { hits[r] = hit; });
}

void Bvh::occluded(std::span<const Ray> rays, std::span<char> blocked, RayStats& stats) const {
  if (rays.size() != blocked.size()) throw std::invalid_argument("Bvh::occluded: sizes differ");
  traverse_packets<true>(rays, stats, [&](std::size_t r, const std::optional<RayHit>& hit) {
    blocked[r] = hit.has_value();
  });
}

namespace {

// visit(r) for each ray r of a packet's mask, lowest first.
template <class Visit>
void for_each_ray(std::uint64_t rays, Visit&& visit) {
  for (; rays != 0; rays &= rays - 1) visit(std::countr_zero(rays));
}

}  // namespace

template <bool kAnyHit, class Report>
void Bvh::traverse_packets(std::span<const Ray> rays, RayStats& stats, Report&& report) const {
  constexpr std::size_t kPacket = 64;
  for (std::size_t first = 0; first < rays.size(); first += kPacket) {
    const std::size_t n = std::min(kPacket, rays.size() - first);
    // The walks of the rays that meet the root's box, a bit each in the
    // masks below.
    std::array<std::optional<Walk>, kPacket> walk;
    std::uint64_t live = 0;
    for (std::size_t r = 0; r < n; ++r) {
      walk[r].emplace(*this);
      if (walk[r]->start(rays[first + r])) live |= std::uint64_t{1} << r;
    }
    // The pushed children with the rays that entered each and the least of
    // their entry distances.
    struct Entry {
      Child child;
      std::uint64_t rays;
      float t;
    };
    Entry stack[kStack];
    int top = 0;
    Entry current{root_, live, 0.0f};
    std::uint64_t done = 0;  // any-hit queries answered
    while (current.rays != 0) {
      if (current.child.count > 0) {
        for_each_ray(current.rays, [&](int r) {
          if (walk[r]->template test_leaf<kAnyHit>(current.child)) done |= std::uint64_t{1} << r;
        });
      } else {
        // Each ray's slab tests, and per child the rays that enter it.
        const Node& node = nodes_[current.child.first];
        // What every child leads to is asked for before the rays' tests, so
        // that those tests hide the fetches.
        for (int c = 0; c < kWidth; ++c)
          if (node.bounds[0][c] <= node.bounds[3][c]) prefetch(node.child[c]);
        std::array<std::uint64_t, kWidth> entered{};
        constexpr float kInf = std::numeric_limits<float>::infinity();
        Float4 least = {kInf, kInf, kInf, kInf};
        for_each_ray(current.rays, [&](int r) {
          Float4 t0, t1;
          walk[r]->slabs(node, t0, t1);
          const Int4 in = t0 <= t1;  // all ones where the ray enters
          least = in ? (t0 < least ? t0 : least) : least;
          for (int c = 0; c < kWidth; ++c) entered[c] |= std::uint64_t(in[c] & 1) << r;
        });
        // Of the children entered, the leaves below those that are nodes of
        // leaves (asking for every child's took the same time for more lines
        // fetched).
        for (int c = 0; c < kWidth; ++c)
          if (entered[c] != 0) prefetch_records_below(node.child[c]);
        alignas(16) std::array<float, kWidth> nearest;
        std::memcpy(nearest.data(), &least, sizeof least);
        // The children entered, nearest first.
        int count = 0;
        std::array<int, kWidth> order;
        for (int c = 0; c < kWidth; ++c) {
          if (entered[c] == 0) continue;
          int k = count++;
          for (; k > 0 && nearest[order[k - 1]] > nearest[c]; --k) order[k] = order[k - 1];
          order[k] = c;
        }
        if (count > 0) {
          for (int k = count - 1; k > 0; --k) {
            assert(top < kStack);
            const int c = order[k];
            stack[top++] = {node.child[c], entered[c], nearest[c]};
          }
          current = {node.child[order[0]], entered[order[0]], nearest[order[0]]};
          continue;
        }
      }
      // The next pushed child, with the rays that may still find a nearer
      // hit there (no ray's entry is before the least).
      current.rays = 0;
      while (top > 0 && current.rays == 0) {
        current = stack[--top];
        std::uint64_t keep = 0;
        for_each_ray(current.rays & ~done,
                     [&](int r) { keep |= std::uint64_t(!(current.t > walk[r]->best_f)) << r; });
        current.rays = keep;
      }
    }
    for (std::size_t r = 0; r < n; ++r) report(first + r, walk[r]->result(stats));
  }
}

}  // namespace sightline::visibility
