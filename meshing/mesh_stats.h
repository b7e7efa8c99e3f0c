#pragma once

#include <string>
#include <vector>

#include "meshing/polyhedron.h"

namespace sightline::meshing {

// Counts and topology of a polyhedron.
struct MeshStats {
  int vertices = 0;
  int edges = 0;
  int faces = 0;
  int boundary_edges = 0;
  int boundary_loops = 0;
  int components = 0;
  bool closed = false;           // no boundary edge
  bool manifold = true;          // every vertex's faces form one fan (OpenMesh::is_manifold)
  int euler_characteristic = 0;  // V - E + F
  double signed_volume = 0.0;  // by the divergence theorem; > 0 for outward faces of a closed mesh
  double area = 0.0;
};

MeshStats mesh_stats(const Polyhedron& mesh);

// The connected component of every face (faces joined across shared edges),
// numbered from 0 in the order of their first faces; `count` receives how many.
std::vector<int> face_components(const Polyhedron& mesh, int* count = nullptr);

// "vertices=V edges=E faces=F boundary_edges=B boundary_loops=L components=C
// closed=yes|no manifold=yes|no euler=X", one line.
std::string format_stats(const MeshStats& stats);

}  // namespace sightline::meshing
