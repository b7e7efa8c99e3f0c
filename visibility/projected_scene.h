#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "meshing/polyhedron.h"
#include "visibility/camera.h"
#include "visibility/edge_selection.h"
#include "visibility/image_grid.h"

namespace sightline::visibility {

// A face, or a piece of one, in the perspective-normalized space of the view:
// image coordinates (px, py) in pixels and a depth that grows away from the
// eye, so that the view is a parallel projection along the depth axis.
struct ProjectedTriangle {
  std::array<glm::dvec3, 3> p;  // orient2d(p0, p1, p2) > 0: the inside is left of each edge
  glm::dvec3 plane;             // depth = plane.x px + plane.y py + plane.z
  int face = -1;                // the mesh face it comes from
  // Bit i set: the edge p[i] -> p[i+1] bounds the region that the faces cover
  // in the image (a silhouette, a boundary, a cut at the near plane), so that
  // a line passing behind it changes its quantitative invisibility. Clear for
  // an edge shared with a neighbour that continues on the other side.
  std::uint8_t coverage_edges = 0;
  // The mesh face across each edge (the triangle's own face across a fan
  // diagonal, -1 across a boundary or a cut). A line that lies on a face skips
  // that face, so for it the edges toward that face bound the coverage too.
  std::array<int, 3> neighbor_face{-1, -1, -1};

  double depth_at(const glm::dvec2& q) const { return plane.x * q.x + plane.y * q.y + plane.z; }
};

struct SceneOptions {
  // Leave out the back faces of closed components that lie wholly beyond the
  // near plane: such a face hides nothing that a front face does not. Open
  // meshes, and closed ones cut by the near plane, keep their back faces.
  bool cull_back_faces = true;
};

// The faces that can hide lines, ready for visibility queries.
struct ProjectedScene {
  View view;
  std::vector<Facing> facing;                // per mesh face
  std::vector<ProjectedTriangle> triangles;  // faces clipped at the near plane, fanned
  ImageGrid grid;                            // over the triangles' image boxes
  int culled_faces = 0;
  int clipped_faces = 0;  // faces cut by the near plane

  // The tolerance below which a depth difference at depth z counts as none:
  // a face never hides a line that lies in its own plane.
  static double depth_tolerance(double z) { return 1e-9 * (std::abs(z) + 1e-300); }
};

// The occluders of the mesh in the view: every face that is not edge-on,
// clipped at the near plane (never wrapped through the eye), fanned into
// triangles, with its coverage edges marked and an image-plane grid over them.
ProjectedScene project_scene(const meshing::Polyhedron& mesh, const View& view,
                             const SceneOptions& options = {});

// Whether the image point q lies in the closed projection of the triangle.
bool covers(const ProjectedTriangle& t, const glm::dvec2& q);

}  // namespace sightline::visibility
