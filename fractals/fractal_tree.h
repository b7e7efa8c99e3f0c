#pragma once

#include "meshing/polyhedron.h"

namespace sightline::fractals {

// A self-similar tree: the trunk stands on the origin along +z; every branch
// carries `branches` children at its tip, each `length_ratio` as long and
// tapering by `radius_ratio`, leaning `angle` degrees away from the parent's
// axis, spread evenly around it and turned by `twist` degrees per level.
struct TreeOptions {
  int depth = 6;        // levels of branching (0: the trunk alone)
  int branches = 3;     // children per branch, 1..8
  double angle = 32.0;  // degrees, 0..90
  double length_ratio = 0.7;
  double radius_ratio = 0.68;
  double twist = 137.5;  // degrees per level
  double trunk_length = 1.0;
  double trunk_radius = 0.07;
  int sides = 6;  // of each branch's prism, 3..32
};

// The largest number of branches of a tree.
constexpr double kMaxTreeBranches = 4'000'000;

// The number of branches: 1 + b + b^2 + ... + b^depth.
double tree_branch_count(const TreeOptions& options);

// The tree as one polyhedron of real geometry: each branch a closed tapered
// prism (a frustum with `sides` sides: top radius = radius_ratio x base
// radius, the next branch's base), capped at both ends, outward normals; a
// child starts on its parent's top cap, sunk by half its radius into the
// parent so that the joint is closed (the prisms interpenetrate there, which
// the hidden-line and hidden-surface code handle). Throws core::InputError for
// options out of range or more than kMaxTreeBranches branches.
meshing::Polyhedron fractal_tree(const TreeOptions& options = {});

}  // namespace sightline::fractals
