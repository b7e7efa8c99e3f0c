#pragma once

#include <optional>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "meshing/polyhedron.h"
#include "visibility/camera.h"
#include "visibility/image_grid.h"
#include "visibility/line_drawing.h"
#include "visibility/world.h"

namespace sightline::visibility {

// A convex solid in the perspective-normalized space of a view, as the
// intersection of half-spaces dot(plane, (x, 1)) <= 0. A flat solid is a
// convex polygon: planes[0] is its plane and the others bound its sides.
struct ConvexSolid {
  std::vector<glm::dvec4> planes;
  bool flat = false;
  int component = -1;      // mesh component
  Box2 box;                // image extent; empty when the solid reaches the near plane
  double min_depth = 0.0;  // nearest depth
};

// The mesh's connected components as convex solids: closed components must be
// convex polyhedra, open ones single convex planar polygons (a floor, a wall).
// Throws core::InputError naming the first component that is neither, with
// the suggestion to use Appel's algorithm.
std::vector<ConvexSolid> convex_solids(const meshing::Polyhedron& mesh, const View& view);

// The part [t0, t1] of the normalized-space segment a-b that the solid hides,
// if any: where the ray from the point toward the eye passes through the solid
// (Roberts' linear program in the segment parameter t and the distance along
// the ray).
std::optional<std::pair<double, double>> hidden_by(const ConvexSolid& solid, const glm::dvec3& a,
                                                   const glm::dvec3& b);

// A hidden-line drawing by Roberts' algorithm (Roberts 1963) for scenes of
// convex solids: phase 1 drops the edges between back faces; phase 2 tests
// each remaining edge against every other solid whose image extent and depth
// can reach it, and keeps the parts none hides. Throws core::InputError when
// a component is not convex. The world's polylines are drawn through the
// solids too, and every line on its object's layer.
LineDrawing draw_roberts(const World& world, const View& view, const HlrOptions& options = {});

// The same for a world of one mesh.
LineDrawing draw_roberts(const meshing::Polyhedron& mesh, const View& view,
                         const HlrOptions& options = {});

}  // namespace sightline::visibility
