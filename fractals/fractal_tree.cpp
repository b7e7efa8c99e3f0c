// A self-similar branching tree (the classic recursive tree of Aono and Kunii,
// "Botanical tree image generation", IEEE CG&A 1984, with fixed ratios):
//   1. P_0 = the trunk; P_{k+1} = the children of the tips of P_k (iterate());
//   2. each branch becomes a capped frustum in one polyhedron.
#include "fractals/fractal_tree.h"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/input_error.h"
#include "fractals/iterate.h"

namespace sightline::fractals {

namespace {

struct Branch {
  glm::dvec3 base, axis, side;  // axis and side: orthonormal
  double length, radius;
};

struct Growth {
  std::vector<Branch> all, tips;
};

// Rodrigues' rotation of v about the unit axis k by `angle` radians.
glm::dvec3 rotate(glm::dvec3 v, glm::dvec3 k, double angle) {
  return v * std::cos(angle) + glm::cross(k, v) * std::sin(angle) +
         k * glm::dot(k, v) * (1.0 - std::cos(angle));
}

void check_options(const TreeOptions& o) {
  using core::format_number;
  auto fail = [](const std::string& what) { throw core::InputError("tree " + what); };
  if (o.depth < 0) fail("depth " + std::to_string(o.depth) + " must not be negative");
  if (o.branches < 1 || o.branches > 8)
    fail("branches " + std::to_string(o.branches) + " must be within 1..8");
  if (o.sides < 3 || o.sides > 32)
    fail("sides " + std::to_string(o.sides) + " must be within 3..32");
  if (!(o.angle >= 0.0 && o.angle <= 90.0))
    fail("angle " + core::format_number(o.angle) + " must be within 0..90 degrees");
  if (!(o.length_ratio > 0.0 && o.length_ratio < 1.0))
    fail("length ratio " + core::format_number(o.length_ratio) +
         " must lie strictly between 0 and 1");
  if (!(o.radius_ratio > 0.0 && o.radius_ratio <= 1.0))
    fail("radius ratio " + core::format_number(o.radius_ratio) + " must lie in (0, 1]");
  if (!std::isfinite(o.twist)) fail("twist " + core::format_number(o.twist) + " must be finite");
  if (!(o.trunk_length > 0.0 && std::isfinite(o.trunk_length)))
    fail("trunk length " + core::format_number(o.trunk_length) + " must be finite and positive");
  if (!(o.trunk_radius > 0.0 && o.trunk_radius < o.trunk_length))
    fail("trunk radius " + core::format_number(o.trunk_radius) +
         " must be positive and less than the trunk length");
  const double count = tree_branch_count(o);
  if (count > kMaxTreeBranches) {
    fail("of depth " + std::to_string(o.depth) + " with " + std::to_string(o.branches) +
         " branches has " + core::format_number(count) + " branches; the limit is 4000000");
  }
}

}  // namespace

double tree_branch_count(const TreeOptions& options) {
  double count = 0.0, level = 1.0;
  for (int k = 0; k <= options.depth && count <= kMaxTreeBranches; ++k) {
    count += level;
    level *= options.branches;
  }
  return count;
}

meshing::Polyhedron fractal_tree(const TreeOptions& options) {
  check_options(options);
  constexpr double kDegree = std::numbers::pi / 180.0;
  // 1. Growth, level by level.
  const Branch trunk{{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, options.trunk_length, options.trunk_radius};
  const Growth grown = iterate(Growth{{trunk}, {trunk}}, options.depth, [&](Growth g, int level) {
    std::vector<Branch> tips;
    for (const Branch& parent : g.tips) {
      const glm::dvec3 tip = parent.base + parent.axis * parent.length;
      const double radius = parent.radius * options.radius_ratio;
      for (int k = 0; k < options.branches; ++k) {
        const double around =
            2.0 * std::numbers::pi * k / options.branches + options.twist * kDegree * (level + 1);
        const glm::dvec3 lean = rotate(parent.side, parent.axis, around);
        const glm::dvec3 hinge = glm::normalize(glm::cross(parent.axis, lean));
        const glm::dvec3 axis = glm::normalize(rotate(parent.axis, hinge, options.angle * kDegree));
        glm::dvec3 side = rotate(parent.side, hinge, options.angle * kDegree);
        side = glm::normalize(side - axis * glm::dot(side, axis));
        tips.push_back({tip - axis * (0.5 * radius), axis, side,
                        parent.length * options.length_ratio, radius});
      }
    }
    g.all.insert(g.all.end(), tips.begin(), tips.end());
    g.tips = std::move(tips);
    return g;
  });
  // 2. One capped frustum per branch.
  meshing::Polyhedron mesh;
  const int n = options.sides;
  mesh.reserve(grown.all.size() * 2 * n, grown.all.size() * 3 * n, grown.all.size() * (n + 2));
  std::vector<meshing::Polyhedron::VertexHandle> bottom(n), top(n);
  for (const Branch& b : grown.all) {
    const glm::dvec3 other = glm::cross(b.axis, b.side);
    const glm::dvec3 end = b.base + b.axis * b.length;
    const double top_radius = b.radius * options.radius_ratio;
    for (int k = 0; k < n; ++k) {
      const double a = 2.0 * std::numbers::pi * k / n;
      const glm::dvec3 radial = b.side * std::cos(a) + other * std::sin(a);
      bottom[k] = mesh.add_vertex(meshing::to_openmesh(b.base + radial * b.radius));
      top[k] = mesh.add_vertex(meshing::to_openmesh(end + radial * top_radius));
    }
    for (int k = 0; k < n; ++k) {
      const int next = (k + 1) % n;
      mesh.add_face(bottom[k], bottom[next], top[next], top[k]);
    }
    mesh.add_face(top);
    mesh.add_face(std::vector(bottom.rbegin(), bottom.rend()));
  }
  mesh.update_face_normals();
  mesh.update_vertex_normals();
  return mesh;
}

}  // namespace sightline::fractals
