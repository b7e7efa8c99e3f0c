#include "visibility/face_table.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace sightline::visibility {

FaceTable face_table(const meshing::Polyhedron& mesh) {
  FaceTable table;
  const std::size_t n = mesh.n_faces();
  table.normal.resize(n);
  table.centroid.resize(n);
  table.triangle.resize(n);
  table.on_boundary.resize(n);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096), [&](const auto& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      const auto f = mesh.face_handle(int(i));
      table.normal[i] = face_normal(mesh, f, &table.centroid[i]);
      // From the face's first vertex: the target of its halfedge.
      const auto start = mesh.next_halfedge_handle(mesh.halfedge_handle(f));
      std::array<int, 3> corner{-1, -1, -1};
      int sides = 0;
      bool boundary = false;
      auto h = start;
      do {
        if (sides < 3) corner[sides] = mesh.from_vertex_handle(h).idx();
        ++sides;
        boundary = boundary || mesh.is_boundary(mesh.opposite_halfedge_handle(h));
        h = mesh.next_halfedge_handle(h);
      } while (h != start);
      table.triangle[i] = sides == 3 ? corner : std::array<int, 3>{-1, -1, -1};
      table.on_boundary[i] = boundary;
    }
  });
  return table;
}

std::vector<Facing> face_facing(const FaceTable& faces, const View& view) {
  std::vector<Facing> facing(faces.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, faces.size(), 4096), [&](const auto& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i)
      facing[i] = facing_of(faces.normal[i], faces.centroid[i], view);
  });
  return facing;
}

}  // namespace sightline::visibility
