#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "core/big_vector.h"
#include "meshing/polyhedron.h"
#include "visibility/camera.h"
#include "visibility/edge_selection.h"
#include "visibility/face_table.h"
#include "visibility/image_grid.h"
#include "visibility/visibility_buffer.h"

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
  // The mesh vertex at each corner (-1 for a point made on the near plane).
  std::array<int, 3> vertex{-1, -1, -1};

  double depth_at(const glm::dvec2& q) const { return plane.x * q.x + plane.y * q.y + plane.z; }
};

struct SceneOptions {
  // Leave out the back faces of closed components that lie wholly beyond the
  // near plane: such a face hides nothing that a front face does not. Open
  // meshes, and closed ones cut by the near plane, keep their back faces.
  bool cull_back_faces = true;
  // Build what the visible-line queries need (grids over the triangles and
  // their coverage edges, the faces that interpenetrate, the adjacency across
  // edges and around vertices). The hidden-surface solvers need only the
  // triangles, their planes and face_triangles.
  bool line_queries = true;
  // The mesh's connected components (meshing::face_components: per face, and
  // their number), when the caller knows them (they do not change with the
  // view); made here when needed otherwise.
  const std::vector<int>* face_components = nullptr;
  int component_count = 0;
  // The mesh's face table (face_table), when the caller keeps one (it does
  // not change with the view either); made here otherwise.
  std::shared_ptr<const FaceTable> faces;
};

// An edge of a triangle that bounds the coverage (Appel's contour lines), as
// 4 * triangle + edge: edge e runs from p[e] to p[e + 1] with the triangle's
// inside on its left (orient2d > 0).
struct CoverageEdge {
  std::uint32_t code = 0;
  std::uint32_t triangle() const { return code / 4; }
  int edge() const { return static_cast<int>(code % 4); }
};

// The faces that can hide lines, ready for visibility queries.
struct ProjectedScene {
  View view;
  std::shared_ptr<const FaceTable> faces;        // the mesh's, as the projection read it
  std::vector<Facing> facing;                    // per mesh face
  core::BigBuffer<ProjectedTriangle> triangles;  // faces clipped at the near plane, fanned
  ImageGrid grid;  // over the triangles' image boxes, by nearest depth
  core::BigVector<CoverageEdge> coverage_edges;  // every coverage edge of every triangle
  ImageGrid coverage_grid;  // over the coverage edges, by their face's nearest depth
  // The triangles of faces that pass through another face (not joined to it
  // in the mesh): only these can be pierced by a mesh edge. Their grid lists
  // positions in this vector.
  std::vector<std::uint32_t> intersecting;
  ImageGrid intersecting_grid;
  // Per mesh face: whether it shares a point with a face it is not joined to
  // (intersecting_faces): passes through it or touches it, as a floor does
  // under an object standing on it. Empty without line queries.
  std::vector<char> touching;
  // For mesh face f, across[face_start[f] .. face_start[f + 1]) names, for
  // each of its polygon edges, the triangle edge on the other side as
  // 4 * triangle + edge (-1 for none). A line that lies on a face leaves the
  // face out, so the edges toward it bound the coverage for that line.
  core::BigVector<std::uint32_t> face_start;
  core::BigVector<std::int32_t> across;
  // The triangles of mesh face f: triangles[face_triangles[f] .. face_triangles[f + 1]).
  core::BigVector<std::uint32_t> face_triangles;
  // The faces around mesh vertex v: faces_around[vertex_start[v] .. vertex_start[v + 1]).
  core::BigVector<std::uint32_t> vertex_start;
  core::BigVector<std::int32_t> faces_around;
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

// The depth plane depth = a px + b py + c through three points (px, py,
// depth) as (a, b, c); not finite when their projection has no area.
glm::dvec3 depth_plane(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2);

// Replaces the depth of every covered pixel of the buffer by its triangle's
// plane at the pixel centre, for the solvers that work in world space (BSP
// tree, ray casting): all solvers then report the same depths.
void depths_from_planes(const ProjectedScene& scene, VisibilityBuffer& buffer);

// The scene's triangles back in world coordinates (the near-plane cuts
// included), for the solvers that work in space: the BSP tree, the ray caster.
core::BigVector<std::array<glm::dvec3, 3>> world_triangles(const ProjectedScene& scene);

// Whether the image point q lies in the closed projection of the triangle.
bool covers(const ProjectedTriangle& t, const glm::dvec2& q);

}  // namespace sightline::visibility
