#pragma once

#include <array>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "core/big_vector.h"

namespace sightline::visibility {

// A ray o + t d, t in [t_min, t_max], world coordinates.
struct Ray {
  glm::dvec3 origin;
  glm::dvec3 direction;  // not zero; need not be unit
  double t_min = 0.0;
  double t_max = 1e300;
};

// The nearest triangle a ray meets: its index in the triangles the hierarchy
// was built over and the ray parameter t.
struct RayHit {
  std::uint32_t triangle = 0;
  double t = 0.0;
};

// The work of ray queries.
struct RayStats {
  std::uint64_t nodes = 0;      // boxes tested
  std::uint64_t triangles = 0;  // triangles tested
};

// A bounding volume hierarchy over triangles in space: a tree of
// axis-aligned boxes, four children to a node, built by the surface area
// heuristic over binned centroids (Wald 2007), with at most kLeafSize
// triangles per leaf. Built once and queried by any number of rays, from any
// eye; the cost of a query grows with the logarithm of the number of
// triangles.
class Bvh {
 public:
  // Six: against four, fewer nodes and a build a tenth faster (its limit of
  // 1.5 times Embree's is met with a margin), for a little more work in
  // cache; eight would cost a tenth more in cache.
  static constexpr int kLeafSize = 6;

  Bvh() = default;
  // Builds over the triangles (in parallel); degenerate triangles are kept
  // (no ray meets them).
  explicit Bvh(std::span<const std::array<glm::dvec3, 3>> triangles);

  // The nearest triangle the ray meets within [t_min, t_max] by the
  // watertight test of Woop, Benthin and Wald (2013), which both triangles
  // that share an edge pass for a ray through it; of equal t, the lowest
  // index. Either side of a triangle counts.
  std::optional<RayHit> intersect(const Ray& ray, RayStats& stats) const;

  // The nearest hits of many rays, each as intersect(ray) gives it, by
  // walks shared by up to 64 rays at a time (Wald, Slusallek, Benthin and
  // Wagner, "Interactive Rendering with Coherent Ray Tracing", 2001): each
  // node is fetched once for the rays that enter it, and each ray's tests
  // are its own. For coherent rays, such as a block of pixels.
  void intersect(std::span<const Ray> rays, std::span<std::optional<RayHit>> hits,
                 RayStats& stats) const;

  // Whether the ray meets any triangle within [t_min, t_max] (the same test;
  // the walk stops at the first hit): a shadow ray's question.
  bool occluded(const Ray& ray, RayStats& stats) const;
  // The same for many rays (blocked[i] for rays[i]), by walks shared as
  // intersect's are: for coherent shadow rays, such as those of a block of
  // pixels toward one light.
  void occluded(std::span<const Ray> rays, std::span<char> blocked, RayStats& stats) const;

  // The nodes of the tree, leaves not counted.
  std::size_t node_count() const { return node_count_; }
  std::size_t triangle_count() const { return triangle_count_; }
  // The bytes the tree holds: its nodes, its leaves' records and where the
  // records below each node start.
  std::size_t memory_bytes() const {
    return node_count_ * sizeof(Node) + leaves_.size() * sizeof(leaves_[0]) +
           records_below_.size() * sizeof(records_below_[0]);
  }
  // The levels of the tree, leaves counted (1 for a tree that is one leaf).
  int depth() const { return depth_; }

  // The tree's cost by the surface area heuristic (MacDonald and Booth,
  // 1990): the nodes a ray through the root's box is expected to test (each
  // node weighted by the ratio of its box's area to the root's, the root
  // counting 1) and the triangles (each leaf's weighted so). Zero for an
  // empty tree. A measure of a tree's quality, to compare builds by.
  struct SahCost {
    double nodes = 0.0;
    double triangles = 0.0;
  };
  SahCost sah_cost() const;

 private:
  static constexpr int kWidth = 4;
  // What a child slot refers to: the node nodes_[first] when count is 0;
  // else a leaf, whose record starts at leaves_[first], of triangles()
  // triangles (the low byte of count) with corners() distinct corners.
  struct Child {  // no initializers: the traversal stack is left uninitialized
    std::uint32_t first;
    std::uint32_t count;
    std::uint32_t triangles() const { return count & 0xff; }
    std::uint32_t corners() const { return count >> 8; }
  };
  // A leaf's record, in 8-byte words: the input indices of its triangles
  // (uint32 each), then their corners (three bytes each, numbering the
  // leaf's distinct corners), then those corners (three doubles each). The
  // triangles of a mesh share corners, so that a leaf of four holds about
  // six, and a ray transforms each once.
  static constexpr std::size_t index_words(std::uint32_t triangles) { return (triangles + 1) / 2; }
  static constexpr std::size_t corner_words(std::uint32_t triangles) {
    return (3 * triangles + 7) / 8;
  }
  static constexpr std::size_t record_words(std::uint32_t triangles, std::uint32_t corners) {
    return index_words(triangles) + corner_words(triangles) + 3 * corners;
  }
  // A node holds the boxes of its four children (two 64-byte cache lines per
  // step down, tested at once): bounds[a][c] and bounds[3 + a][c] are the
  // low and high planes along axis a of child c, rounded outward; a missing
  // child has an empty box.
  struct alignas(64) Node {
    float bounds[6][kWidth];
    Child child[kWidth];
  };
  static_assert(sizeof(Node) == 128);
  struct Builder;
  struct Walk;
  // Asks for the lines of what a child leads to: a leaf's record, or a
  // node; and, for a node whose children are all leaves, their records too,
  // so that a walk entering a node does not wait for the node before
  // asking for its leaves.
  void prefetch(const Child& child) const;
  void prefetch_records_below(const Child& child) const;
  // Step 4 of the build: the leaves' records, the leaves pointed at them,
  // and where the records below each node of leaves lie.
  void write_leaves(Builder& builder, std::span<const std::array<glm::dvec3, 3>> triangles);
  // The walk of intersect and occluded: the nearest hit, or any first one.
  template <bool kAnyHit>
  std::optional<RayHit> traverse(const Ray& ray, RayStats& stats) const;
  // The walks shared by up to 64 rays at a time: report(i, hit) for each.
  template <bool kAnyHit, class Report>
  void traverse_packets(std::span<const Ray> rays, RayStats& stats, Report&& report) const;
  struct Free {
    void operator()(Node* p) const { std::free(p); }
  };

  // Room for the most nodes a tree over n triangles can have (n - 1),
  // allocated but untouched beyond the node_count_ used: pages never written
  // are never mapped.
  std::unique_ptr<Node[], Free> nodes_;
  std::size_t node_count_ = 0;
  std::array<float, 6> root_bounds_{};  // low x, y, z, then high x, y, z
  Child root_{0, 0};
  core::BigBuffer<double> leaves_;  // the leaves' records, in the order of the build's references
  // Per node whose children are all leaves: the word where their records
  // start (which lie together), shifted up 16 bits, and how many words they
  // take; 0 for a node with a child that is a node.
  core::BigBuffer<std::uint64_t> records_below_;
  std::size_t triangle_count_ = 0;
  int depth_ = 0;
};

}  // namespace sightline::visibility
