#pragma once

#include <array>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "meshing/big_vector.h"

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

// A bounding volume hierarchy over triangles in space: a binary tree of
// axis-aligned boxes built by the surface area heuristic over binned
// centroids (Wald 2007), with at most kLeafSize triangles per leaf. Built once
// and queried by any number of rays, from any eye; the cost of a query grows
// with the logarithm of the number of triangles.
class Bvh {
 public:
  static constexpr int kLeafSize = 4;

  Bvh() = default;
  // Builds over the triangles (in parallel); degenerate triangles are kept
  // (no ray meets them).
  explicit Bvh(std::span<const std::array<glm::dvec3, 3>> triangles);

  // The nearest triangle the ray meets within [t_min, t_max] by the
  // watertight test of Woop, Benthin and Wald (2013), which both triangles
  // that share an edge pass for a ray through it; of equal t, the lowest
  // index. Either side of a triangle counts.
  std::optional<RayHit> intersect(const Ray& ray, RayStats& stats) const;

  std::size_t node_count() const { return node_count_; }
  std::size_t triangle_count() const { return triangles_.size(); }
  int depth() const { return depth_; }

 private:
  struct Node {
    std::array<float, 3> lo, hi;  // rounded outward
    std::uint32_t first;          // leaf: first triangle; interior: the left child (right = +1)
    std::uint32_t count;          // triangles in a leaf; 0 for an interior node
  };
  struct Builder;
  struct Free {
    void operator()(Node* p) const { std::free(p); }
  };

  // Room for the most nodes a tree over n triangles can have (2n, the pairs
  // of children aligned),
  // allocated but untouched beyond the node_count_ used: pages never written
  // are never mapped.
  std::unique_ptr<Node[], Free> nodes_;
  std::size_t node_count_ = 0;
  meshing::BigVector<std::array<glm::dvec3, 3>> triangles_;  // in leaf order
  meshing::BigVector<std::uint32_t> index_;                  // leaf order -> input index
  int depth_ = 0;
};

}  // namespace sightline::visibility
