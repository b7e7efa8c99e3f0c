#include "meshing/polyhedron.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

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

void update_normals(Polyhedron& mesh, NormalsToUpdate which) {
  // Each element's normal is written by one task and read only after the loop.
  constexpr std::size_t kGrain = 1 << 14;
  tbb::parallel_for(tbb::blocked_range<int>(0, static_cast<int>(mesh.n_faces()), kGrain),
                    [&mesh](const tbb::blocked_range<int>& range) {
                      for (int f = range.begin(); f != range.end(); ++f) {
                        const Polyhedron::FaceHandle fh(f);
                        mesh.set_normal(fh, mesh.calc_face_normal(fh));
                      }
                    });
  if (which == NormalsToUpdate::faces) return;
  tbb::parallel_for(tbb::blocked_range<int>(0, static_cast<int>(mesh.n_vertices()), kGrain),
                    [&mesh](const tbb::blocked_range<int>& range) {
                      for (int v = range.begin(); v != range.end(); ++v) {
                        const Polyhedron::VertexHandle vh(v);
                        mesh.set_normal(vh, mesh.calc_vertex_normal(vh));
                      }
                    });
}

}  // namespace sightline::meshing
