#pragma once

#include <span>
#include <vector>

#include "curves/bezier_patch.h"

namespace sightline::meshing {

// The Utah teapot: Martin Newell's 32 bicubic Bezier patches (1975) in his own
// coordinates (z up, the base at z = 0, about 6.4 units wide from spout tip to
// handle): rim 0-3, body 4-11, handle 12-15, spout 16-19, lid 20-27, bottom
// 28-31.
std::vector<curves::BezierPatch> teapot();

// The teapot's parts, in the order of its patches: rim, body, handle, spout,
// lid and bottom, each `count` patches from patch `first`.
struct TeapotPart {
  const char* name;
  int first;
  int count;
};
std::span<const TeapotPart> teapot_parts();

// The 290 distinct control points the patches share, and each patch's 16
// indices into them (row-major, i along u).
struct PatchTable {
  std::vector<glm::dvec3> points;
  std::vector<std::vector<int>> patches;
};
PatchTable teapot_table();

}  // namespace sightline::meshing
