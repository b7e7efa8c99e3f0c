// Binary space-partitioning trees (Fuchs, Kedem and Naylor, "On Visible
// Surface Generation by A Priori Tree Structures", 1980; Foley et al. 15.5.2).
// Build, per node, from a list of convex polygons:
//   1. Choose the splitting plane: of up to kCandidates polygons spread over
//      the list, the one whose plane crosses few others and leaves the sides
//      balanced (kSplitWeight crossings against the difference of the sides).
//   2. Classify every polygon: in the plane (kept at the node), in front,
//      behind, or across (split into a front and a back part).
//   3. Build the front and back lists likewise (an explicit stack: no
//      recursion, whatever the depth).
// Draw, from an eye:
//   4. At each node, the subtree on the side away from the eye first, then the
//      node's polygons, then the side of the eye (an orthographic eye lies at
//      infinity against the view direction).
//   5. Each polygon: to view space, clipped at the near plane, projected and
//      painted over what was there.
#include "visibility/bsp_tree.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/progress.h"
#include "meshing/plane_equation.h"
#include "visibility/clip.h"
#include "visibility/scan_convert.h"

namespace sightline::visibility {

namespace {

constexpr int kCandidates = 8;
// A split costs as much as this much imbalance between the two sides: a
// balanced tree keeps the depth, and so the drawing's stack, logarithmic.
constexpr double kSplitWeight = 8.0;

enum Side : int { kOn = 0, kFront = 1, kBack = 2, kBoth = 3 };

using Polygon = std::vector<glm::dvec3>;

int side_of(const Polygon& polygon, const glm::dvec4& plane, double tolerance) {
  int side = kOn;
  for (const auto& p : polygon) {
    const double f = glm::dot(glm::dvec3(plane), p) + plane.w;
    if (f > tolerance) side |= kFront;
    if (f < -tolerance) side |= kBack;
  }
  return side;
}

void split(const Polygon& polygon, const glm::dvec4& plane, double tolerance, Polygon& front,
           Polygon& back) {
  front.clear();
  back.clear();
  const std::size_t n = polygon.size();
  auto offset = [&](const glm::dvec3& p) {
    const double f = glm::dot(glm::dvec3(plane), p) + plane.w;
    return std::abs(f) <= tolerance ? 0.0 : f;
  };
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec3 &a = polygon[i], &b = polygon[(i + 1) % n];
    const double fa = offset(a), fb = offset(b);
    if (fa >= 0.0) front.push_back(a);
    if (fa <= 0.0) back.push_back(a);
    if ((fa < 0.0 && fb > 0.0) || (fa > 0.0 && fb < 0.0)) {
      const glm::dvec3 m = a + (fa / (fa - fb)) * (b - a);
      front.push_back(m);
      back.push_back(m);
    }
  }
}

// The unit-normal plane of a polygon (Newell's normal: robust for slivers).
glm::dvec4 plane_of(const Polygon& polygon) {
  const meshing::Plane p = meshing::newell_plane(polygon);
  const double length = glm::length(p.normal());
  return length > 0.0 ? glm::dvec4(p.a, p.b, p.c, p.d) / length : glm::dvec4(0.0);
}

}  // namespace

BspTree::BspTree(std::span<const std::array<glm::dvec3, 3>> triangles) {
  // The polygons, and the distance below which a point counts as in a plane.
  std::vector<Polygon> pool;
  std::vector<std::uint32_t> ids;
  glm::dvec3 lo(1e300), hi(-1e300);
  for (std::size_t k = 0; k < triangles.size(); ++k) {
    const glm::dvec4 plane = plane_of({triangles[k].begin(), triangles[k].end()});
    if (glm::dvec3(plane) == glm::dvec3(0.0)) continue;  // degenerate: no plane, no area
    pool.emplace_back(triangles[k].begin(), triangles[k].end());
    ids.push_back(static_cast<std::uint32_t>(k));
    for (const auto& p : triangles[k]) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  }
  const double tolerance = pool.empty() ? 0.0 : 1e-9 * glm::length(hi - lo);
  // Progress: each polygon carries a share of the work, 1 for a triangle,
  // split between the parts of a split; a share is done when its polygon
  // lies in a node's plane.
  std::vector<double> share(pool.size(), 1.0);
  core::ProgressTask progress("bsp tree build", static_cast<double>(pool.size()));
  polygon_start_.push_back(0);
  if (pool.empty()) return;
  struct Work {
    std::int32_t node;
    std::vector<std::uint32_t> list;
    int level;
  };
  std::vector<Work> stack;
  std::vector<std::uint32_t> all(pool.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<std::uint32_t>(i);
  nodes_.emplace_back();
  stack.push_back({0, std::move(all), 1});
  Polygon front, back;
  while (!stack.empty()) {
    Work work = std::move(stack.back());
    stack.pop_back();
    depth_ = std::max(depth_, work.level);
    const std::vector<std::uint32_t>& list = work.list;
    // 1. The splitting plane.
    std::uint32_t best = list[0];
    double best_cost = 1e300;
    const std::size_t candidates = std::min<std::size_t>(kCandidates, list.size());
    for (std::size_t c = 0; c < candidates; ++c) {
      const std::uint32_t candidate = list[c * list.size() / candidates];
      const glm::dvec4 plane = plane_of(pool[candidate]);
      std::array<std::size_t, 4> count{};
      for (std::uint32_t i : list) ++count[side_of(pool[i], plane, tolerance)];
      const double front_count = double(count[kFront] + count[kBoth]);
      const double back_count = double(count[kBack] + count[kBoth]);
      const double cost = kSplitWeight * double(count[kBoth]) + std::abs(front_count - back_count);
      if (cost < best_cost) {
        best_cost = cost;
        best = candidate;
      }
    }
    const glm::dvec4 plane = plane_of(pool[best]);
    // 2. Classification.
    std::vector<std::uint32_t> in_front, behind;
    Node node;
    node.plane = plane;
    node.first = static_cast<std::uint32_t>(polygon_id_.size());
    for (std::uint32_t i : list) {
      const int side = i == best ? kOn : side_of(pool[i], plane, tolerance);
      if (side == kOn) {
        points_.insert(points_.end(), pool[i].begin(), pool[i].end());
        polygon_start_.push_back(static_cast<std::uint32_t>(points_.size()));
        polygon_id_.push_back(ids[i]);
        ++node.count;
        progress.advance(share[i]);
      } else if (side == kFront) {
        in_front.push_back(i);
      } else if (side == kBack) {
        behind.push_back(i);
      } else {
        split(pool[i], plane, tolerance, front, back);
        check_solver_work("bsp", ++splits_, max_solver_splits(triangles.size()), "polygon splits",
                          triangles.size());
        const int parts = (front.size() >= 3) + (back.size() >= 3);
        if (parts == 0) progress.advance(share[i]);
        for (Polygon* part : {&front, &back}) {
          if (part->size() < 3) continue;
          pool.push_back(*part);
          ids.push_back(ids[i]);
          share.push_back(share[i] / parts);
          (part == &front ? in_front : behind)
              .push_back(static_cast<std::uint32_t>(pool.size() - 1));
        }
      }
    }
    // 3. The children.
    for (auto* child : {&in_front, &behind}) {
      if (child->empty()) continue;
      const auto index = static_cast<std::int32_t>(nodes_.size());
      (child == &in_front ? node.front : node.back) = index;
      nodes_.emplace_back();
      stack.push_back({index, std::move(*child), work.level + 1});
    }
    nodes_[work.node] = node;
  }
}

VisibilityBuffer BspTree::draw(const View& view, SolverStats& stats) const {
  VisibilityBuffer buffer(view.camera.width, view.camera.height);
  const PixelRect image{0, 0, buffer.width, buffer.height};
  const bool perspective = view.camera.projection == Projection::perspective;
  std::uint64_t visited = 0, drawn = 0, painted = 0;
  std::vector<glm::dvec3> in_view;
  std::vector<ClippedVertex> clipped;
  std::vector<glm::dvec3> corners;
  std::vector<glm::dvec2> outline;
  auto paint = [&](std::uint32_t polygon) {
    // 5. Near clip, projection, painting.
    in_view.clear();
    for (std::uint32_t i = polygon_start_[polygon]; i < polygon_start_[polygon + 1]; ++i)
      in_view.push_back(view.to_view(points_[i]));
    clip_polygon_near(in_view, view.near, clipped);
    if (clipped.size() < 3) return;
    corners.clear();
    outline.clear();
    for (const auto& v : clipped) {
      corners.push_back(view.to_image(v.point));
      outline.emplace_back(corners.back().x, corners.back().y);
    }
    // The depth plane of the piece in this view, through three of its corners.
    const glm::dvec3 plane = depth_plane(corners[0], corners[1], corners[2]);
    if (!(std::isfinite(plane.x) && std::isfinite(plane.y))) return;  // edge-on
    ++drawn;
    const auto id = static_cast<std::int32_t>(polygon_id_[polygon]);
    scan_convert_polygon(outline, image, [&](int row, int x0, int x1) {
      const double yc = row + 0.5;
      for (int x = x0; x < x1; ++x) {
        buffer.triangle[buffer.index(x, row)] = id;
        buffer.depth[buffer.index(x, row)] = plane.x * (x + 0.5) + plane.y * yc + plane.z;
      }
      painted += static_cast<std::uint64_t>(x1 - x0);
    });
  };
  // 4. Back to front: a stack of (node, emit) where emit paints the node's
  //    own polygons after its far side.
  std::vector<std::pair<std::int32_t, bool>> stack;
  if (!nodes_.empty()) stack.emplace_back(0, false);
  core::ProgressTask progress("bsp tree drawing", static_cast<double>(polygon_count()));
  while (!stack.empty()) {
    const auto [index, emit] = stack.back();
    stack.pop_back();
    const Node& node = nodes_[index];
    if (emit) {
      for (std::uint32_t i = node.first; i < node.first + node.count; ++i) paint(i);
      progress.advance(node.count);
      continue;
    }
    ++visited;
    const glm::dvec3 normal(node.plane);
    const bool eye_in_front = perspective ? glm::dot(normal, view.camera.eye) + node.plane.w >= 0.0
                                          : glm::dot(normal, view.forward) <= 0.0;
    const std::int32_t near = eye_in_front ? node.front : node.back;
    const std::int32_t far = eye_in_front ? node.back : node.front;
    if (near >= 0) stack.emplace_back(near, false);
    stack.emplace_back(index, true);
    if (far >= 0) stack.emplace_back(far, false);
  }
  stats.add("nodes_visited", visited);
  stats.add("polygons_drawn", drawn);
  stats.add("painted_px", painted);
  return buffer;
}

VisibilityBuffer solve_bsp_tree(const ProjectedScene& scene, SolverStats& stats) {
  const auto start = std::chrono::steady_clock::now();
  const BspTree tree(world_triangles(scene));
  stats.build_ms +=
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  stats.add("bsp_nodes", tree.node_count());
  stats.add("bsp_polygons", tree.polygon_count());
  stats.add("bsp_splits", tree.split_count());
  stats.add("bsp_depth", static_cast<std::uint64_t>(tree.depth()));
  VisibilityBuffer buffer = tree.draw(scene.view, stats);
  depths_from_planes(scene, buffer);
  return buffer;
}

}  // namespace sightline::visibility
