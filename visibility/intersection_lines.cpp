// Intersection lines: where two faces of a polyhedron cross.
//  1. The pairs of faces that share a point but no vertex
//     (intersecting_face_pairs: a uniform grid, box and plane screens, exact
//     decisions).
//  2. Each face of a pair split into its fan triangles, each triangle's
//     edges marked that are edges of the face (not inner diagonals).
//  3. For every triangle of one face and every triangle of the other, the
//     segment where they cross, constructed exactly; a segment along a
//     marked edge is a touch, not a crossing, and is dropped; a segment met
//     twice (along an inner diagonal) is kept once.
#include "visibility/intersection_lines.h"

#include <algorithm>
#include <array>
#include <string>

#include "core/input_error.h"
#include "meshing/triangulate_polygon.h"
#include "visibility/intersecting_faces.h"
#include "visibility/predicates.h"

namespace sightline::visibility {

namespace {

using Triangle = std::array<glm::dvec3, 3>;

// A fan triangle of a face and which of its edges are the face's own.
struct FaceTriangle {
  Triangle corners;
  unsigned face_edges = 0;  // bit k: corner k to corner k + 1
};

// Step 2.
void face_triangles(const meshing::Polyhedron& mesh, int face, std::vector<glm::dvec3>& polygon,
                    std::vector<std::array<int, 3>>& fan, std::vector<FaceTriangle>& out) {
  polygon.clear();
  for (auto v : mesh.fv_range(meshing::Polyhedron::FaceHandle(face)))
    polygon.push_back(meshing::to_glm(mesh.point(v)));
  meshing::triangulate_polygon(polygon, fan);
  const int n = static_cast<int>(polygon.size());
  out.clear();
  for (const auto& c : fan) {
    FaceTriangle t{{polygon[c[0]], polygon[c[1]], polygon[c[2]]}, 0};
    for (int k = 0; k < 3; ++k) {
      const int p = c[k], q = c[(k + 1) % 3];
      if (q == (p + 1) % n || p == (q + 1) % n) t.face_edges |= 1u << k;
    }
    out.push_back(t);
  }
}

bool same_segment(const WorldSegment& s, const std::array<glm::dvec3, 2>& e) {
  return (s.a == e[0] && s.b == e[1]) || (s.a == e[1] && s.b == e[0]);
}

}  // namespace

std::vector<WorldSegment> intersection_lines(const meshing::Polyhedron& mesh) {
  std::vector<WorldSegment> out;
  std::vector<glm::dvec3> polygon;
  std::vector<std::array<int, 3>> fan;
  std::vector<FaceTriangle> first, second;
  // Step 1.
  for (const FacePair& pair : intersecting_face_pairs(mesh)) {
    const int f = static_cast<int>(pair.a), g = static_cast<int>(pair.b);
    face_triangles(mesh, f, polygon, fan, first);
    face_triangles(mesh, g, polygon, fan, second);
    // Step 3.
    const std::size_t start = out.size();
    for (const FaceTriangle& s : first)
      for (const FaceTriangle& t : second) {
        const auto crossing = triangle_crossing(s.corners, s.face_edges, t.corners, t.face_edges);
        if (!crossing || (*crossing)[0] == (*crossing)[1]) continue;
        if (std::any_of(out.begin() + static_cast<std::ptrdiff_t>(start), out.end(),
                        [&](const WorldSegment& w) { return same_segment(w, *crossing); }))
          continue;
        out.push_back({(*crossing)[0], (*crossing)[1], EdgeKind::intersection, f, g});
      }
    if (out.size() > kMaxIntersectionPieces)
      throw core::InputError("intersection lines: the faces cross in more than " +
                             std::to_string(kMaxIntersectionPieces) + " pieces");
  }
  return out;
}

}  // namespace sightline::visibility
