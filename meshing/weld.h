#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "meshing/face_list.h"
#include "meshing/polyhedron.h"

namespace sightline::meshing {

// Polygons over sample points before they share vertices: what tessellation
// produces patch by patch (and what a triangle-soup file such as STL holds).
struct FaceSoup {
  std::vector<glm::dvec3> points;
  std::vector<glm::dvec3> normals;  // one per point (surface normals), or empty
  FaceList faces;                   // indices into points, counter-clockwise
  std::vector<int> groups;          // per face: the patch it came from, or empty
};

struct WeldOptions {
  // Points closer than this are one vertex; 0 chooses 1e-9 of the soup's
  // bounding-box diagonal.
  double tolerance = 0.0;
  // Merge coincident points at all (off for indexed mesh files, whose
  // vertices are kept as given).
  bool merge = true;
  // Flip whole groups (patches) so that neighbours agree, then whole connected
  // components so that each encloses a positive signed volume (normals out).
  bool orient = true;
  // Report the vertex each soup point became (WeldReport::vertex_of_point).
  bool map_points = false;
};

// What welding did, for statistics and tests.
struct WeldReport {
  int merged_points = 0;     // points that joined an earlier vertex
  int degenerate_faces = 0;  // faces dropped: fewer than 3 distinct vertices or zero area
  int flipped_groups = 0;    // groups reversed to orient the mesh
  int split_vertices = 0;    // vertices duplicated where separate fans of faces met
  int split_faces = 0;       // faces given their own vertices at non-manifold edges
  // With WeldOptions::map_points, per soup point: the index of the vertex it
  // became (where a vertex was split, the first fan's), or -1 for a point
  // that no kept face uses.
  std::vector<int> vertex_of_point;
};

// The polyhedron of the soup: coincident points welded into one vertex (its
// normal the normalized sum of the welded surface normals), repeated vertices
// removed from each face and faces without area dropped (a quad at a pole
// becomes a triangle), orientation made consistent, a vertex where separate
// fans of faces touch split into one per fan, and faces that would make an
// edge non-manifold added with vertices of their own. The soup is taken by
// value: a soup moved in lends its arrays to the work (a big file's soup is
// not copied).
Polyhedron weld(FaceSoup soup, const WeldOptions& options = {}, WeldReport* report = nullptr);

}  // namespace sightline::meshing
