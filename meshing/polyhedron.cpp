#include "meshing/polyhedron.h"

#include "core/big_vector.h"

namespace sightline::meshing {

void reserve_polyhedron(Polyhedron& mesh, std::size_t vertices, std::size_t edges,
                        std::size_t faces) {
  mesh.reserve(vertices, edges, faces);
  if (mesh.n_vertices() != 0 || mesh.n_edges() != 0 || mesh.n_faces() != 0) return;
  // One element of each kind shows where each array's reserved block starts
  // (OpenMesh keeps the containers private); the block is advised, then the
  // element removed again (the capacity stays).
  mesh.resize(1, 1, 1);
  const Polyhedron::VertexHandle v(0);
  const Polyhedron::EdgeHandle e(0);
  const Polyhedron::FaceHandle f(0);
  core::advise_huge_pages(&mesh.vertex(v), vertices * sizeof(mesh.vertex(v)));
  core::advise_huge_pages(&mesh.edge(e), edges * sizeof(mesh.edge(e)));
  core::advise_huge_pages(&mesh.face(f), faces * sizeof(mesh.face(f)));
  core::advise_huge_pages(&mesh.point(v), vertices * sizeof(Polyhedron::Point));
  if (mesh.has_vertex_normals())
    core::advise_huge_pages(&mesh.normal(v), vertices * sizeof(Polyhedron::Normal));
  if (mesh.has_face_normals())
    core::advise_huge_pages(&mesh.normal(f), faces * sizeof(Polyhedron::Normal));
  mesh.resize(0, 0, 0);
}

}  // namespace sightline::meshing
