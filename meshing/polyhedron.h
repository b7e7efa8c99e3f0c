#pragma once

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <glm/glm.hpp>

#include "core/box.h"

namespace sightline::meshing {

// The one polyhedron type of sightline: OpenMesh with double-precision points
// and normals. Faces are counter-clockwise seen from outside; normals point out.
struct PolyhedronTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  VertexAttributes(OpenMesh::Attributes::Normal);
  FaceAttributes(OpenMesh::Attributes::Normal);
};

using Polyhedron = OpenMesh::PolyMesh_ArrayKernelT<PolyhedronTraits>;
using TriPolyhedron = OpenMesh::TriMesh_ArrayKernelT<PolyhedronTraits>;

// A vertex normal that is not set: zero (shading then takes the faces'
// normals around the vertex). OpenMesh leaves the normal of a new vertex
// uninitialized, so whoever adds vertices sets their normals, to this where
// there is none.
inline const OpenMesh::Vec3d kNoNormal(0.0, 0.0, 0.0);

// The only conversions between GLM and OpenMesh vectors.
inline OpenMesh::Vec3d to_openmesh(const glm::dvec3& v) {
  return {v.x, v.y, v.z};
}
inline glm::dvec3 to_glm(const OpenMesh::Vec3d& v) {
  return {v[0], v[1], v[2]};
}

// OpenMesh's reserve for an empty polyhedron, its large arrays (connectivity,
// points, normals) marked for huge pages before anything is written to them:
// on a virtual machine a mesh of millions of faces then costs a page fault per
// 2 MiB rather than per 4 KiB.
void reserve_polyhedron(Polyhedron& mesh, std::size_t vertices, std::size_t edges,
                        std::size_t faces);

// Which normals update_normals computes.
enum class NormalsToUpdate { faces, faces_and_vertices };

// OpenMesh's update_face_normals, then (for faces_and_vertices)
// update_vertex_normals, with the same values, the faces and vertices shared
// among the cores.
void update_normals(Polyhedron& mesh, NormalsToUpdate which);

// Bytes a polyhedron of `vertices` and `faces` takes in OpenMesh, plus the
// text of its file: the estimate core::check_memory is given for a mesh.
inline double mesh_bytes(double vertices, double faces) {
  return 220.0 * vertices + 120.0 * faces;
}

// The box around the mesh's vertices (empty for a mesh without vertices).
template <class Mesh>
core::Box3 bounding_box(const Mesh& mesh) {
  core::Box3 box;
  for (auto v : mesh.vertices()) box.add(to_glm(mesh.point(v)));
  return box;
}

}  // namespace sightline::meshing
