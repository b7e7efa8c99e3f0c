#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "meshing/polyhedron.h"
#include "visibility/camera.h"

namespace sightline::visibility {

// How a face turns to the eye: toward it, away from it, or edge-on (its
// projection has zero area).
enum class Facing : std::uint8_t { front, back, edge_on };

// Why a line is drawn. Mesh edges in order of precedence (an iso-parameter
// line that is also a silhouette is drawn as a silhouette); then the lines
// that are not edges: `curve` a 3D curve or polyline drawn through the
// scene, `contour` a level set of height, `intersection` where two faces
// cross, `hatch` a stroke of tone.
enum class EdgeKind : std::uint8_t {
  boundary,
  non_manifold,
  silhouette,
  crease,
  iso,
  smooth,
  curve,
  contour,
  intersection,
  hatch
};

// The name of the kind as used in SVG layers and summaries ("silhouette", ...).
std::string_view edge_kind_name(EdgeKind kind);

// The normal of a face by Newell's method (not normalized: its length is twice
// the face's area; zero for a degenerate face), and its vertices' centroid.
glm::dvec3 face_normal(const meshing::Polyhedron& mesh, meshing::Polyhedron::FaceHandle f,
                       glm::dvec3* centroid = nullptr);

struct EdgeSelectionOptions {
  bool all_edges = false;      // every edge not between back faces, for wireframes
  double crease_angle = 30.0;  // degrees between the faces' normals
  bool intersections = false;  // also the lines where faces cross (intersection_lines)
};

// A line to draw in world coordinates: a mesh edge chosen for drawing, or a
// piece of a 3D polyline, with the faces it lies on (-1 where there is none):
// those faces never hide it.
struct WorldSegment {
  glm::dvec3 a, b;
  EdgeKind kind = EdgeKind::smooth;
  int face0 = -1, face1 = -1;
  int vertex_a = -1, vertex_b = -1;  // the mesh vertices at a and b (-1 for none)
  // This segment starts where the one before it in the list ends, at a mesh
  // vertex, so that a visibility algorithm may carry its state across.
  bool continues = false;
  int layer = -1;  // the drawing's layer (LineDrawing::layers); -1: by edge kind
};

// The facing of every face of the mesh as seen from the view (Newell normal;
// edge-on when the cosine to the eye is below 1e-12).
std::vector<Facing> face_facing(const meshing::Polyhedron& mesh, const View& view);

// The facing of a face of Newell normal `normal` (face_normal's, not unit)
// and centroid `centroid` as seen from the view: face_facing's rule.
Facing facing_of(const glm::dvec3& normal, const glm::dvec3& centroid, const View& view);

// The edges of a hidden-line drawing: boundary edges (one face) whichever way
// the face turns; non-manifold edges (three or more faces meeting, which a
// welded mesh keeps as coincident edges) once; silhouette edges between faces
// that face differently; crease edges where the faces' normals differ by more
// than the crease angle; with `all_edges`, every other edge too. An edge whose
// faces are all back-facing is never selected. Edges are those of the
// polygons, not of a triangulation.
std::vector<WorldSegment> select_edges(const meshing::Polyhedron& mesh,
                                       std::span<const Facing> facing,
                                       const EdgeSelectionOptions& options = {});

}  // namespace sightline::visibility
