#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "core/big_vector.h"
#include "visibility/camera.h"
#include "visibility/projected_scene.h"
#include "visibility/visibility_buffer.h"

namespace sightline::visibility {

// A binary space-partitioning tree over triangles in space (Fuchs, Kedem and
// Naylor 1980): each node holds a splitting plane and the polygons in it, its
// children the polygons in front and behind, polygons that cross a plane
// split in two. Built once, it is drawn back to front from any eye.
class BspTree {
 public:
  BspTree() = default;
  // Builds the tree; each node's plane is the one of a few candidate polygons
  // that best trades the polygons it splits against the balance of its two
  // sides. Polygon ids are the triangles' indices. Throws core::InputError
  // when the splits pass max_solver_splits(n).
  explicit BspTree(std::span<const std::array<glm::dvec3, 3>> triangles);

  // The polygons back to front from the view's eye: at each node the subtree
  // on the far side of its plane, the node's polygons, then the near side.
  // Each is clipped at the near plane and painted over what was there with
  // the shared fill rule. Ids in the buffer are triangle indices; depths those
  // of the painted polygon's plane in this view. Work: nodes_visited,
  // polygons_drawn, painted_px.
  VisibilityBuffer draw(const View& view, SolverStats& stats) const;

  std::size_t node_count() const { return nodes_.size(); }
  std::size_t polygon_count() const {
    return polygon_start_.empty() ? 0 : polygon_start_.size() - 1;
  }
  std::size_t split_count() const { return splits_; }
  int depth() const { return depth_; }

 private:
  struct Node {
    glm::dvec4 plane;         // n . x + d = 0, n toward the front side
    std::uint32_t first = 0;  // the node's polygons: [first, first + count)
    std::uint32_t count = 0;
    std::int32_t front = -1, back = -1;
  };
  std::vector<Node> nodes_;
  // Polygon i has corners points_[polygon_start_[i] .. polygon_start_[i + 1]),
  // and came from triangle polygon_id_[i]; a node's polygons are consecutive.
  core::BigVector<glm::dvec3> points_;
  core::BigVector<std::uint32_t> polygon_start_;
  core::BigVector<std::uint32_t> polygon_id_;
  std::size_t splits_ = 0;
  int depth_ = 0;
};

// The solver: a tree over the scene's triangles in world space (its time is
// build_ms), drawn from the scene's eye, depths taken from the triangles'
// planes. Work: bsp_nodes, bsp_splits, bsp_depth, and draw's.
VisibilityBuffer solve_bsp_tree(const ProjectedScene& scene, SolverStats& stats);

}  // namespace sightline::visibility
