#include "meshing/mesh_stats.h"

#include <algorithm>
#include <queue>

namespace sightline::meshing {

MeshStats mesh_stats(const Polyhedron& mesh) {
  MeshStats s;
  s.vertices = static_cast<int>(mesh.n_vertices());
  s.edges = static_cast<int>(mesh.n_edges());
  s.faces = static_cast<int>(mesh.n_faces());
  for (auto e : mesh.edges()) s.boundary_edges += e.is_boundary() ? 1 : 0;
  s.closed = s.boundary_edges == 0;
  for (auto v : mesh.vertices()) s.manifold = s.manifold && mesh.is_manifold(v);
  s.euler_characteristic = s.vertices - s.edges + s.faces;
  // Boundary loops: walk each boundary halfedge cycle once.
  std::vector<char> seen(mesh.n_halfedges(), 0);
  for (auto h : mesh.halfedges()) {
    if (!h.is_boundary() || seen[h.idx()]) continue;
    ++s.boundary_loops;
    auto walk = h;
    do {
      seen[walk.idx()] = 1;
      walk = walk.next();
    } while (walk != h && !seen[walk.idx()]);
  }
  // Components over faces and vertices.
  std::vector<int> component(mesh.n_vertices(), -1);
  for (auto start : mesh.vertices()) {
    if (component[start.idx()] >= 0) continue;
    std::queue<OpenMesh::SmartVertexHandle> queue;
    queue.push(start);
    component[start.idx()] = s.components;
    while (!queue.empty()) {
      auto v = queue.front();
      queue.pop();
      for (auto w : v.vertices()) {
        if (component[w.idx()] < 0) {
          component[w.idx()] = s.components;
          queue.push(w);
        }
      }
    }
    ++s.components;
  }
  for (auto f : mesh.faces()) {
    std::vector<glm::dvec3> p;
    for (auto v : f.vertices()) p.push_back(to_glm(mesh.point(v)));
    for (std::size_t i = 1; i + 1 < p.size(); ++i) {
      s.signed_volume += glm::dot(p[0], glm::cross(p[i], p[i + 1])) / 6.0;
      s.area += 0.5 * glm::length(glm::cross(p[i] - p[0], p[i + 1] - p[0]));
    }
  }
  return s;
}

std::string format_stats(const MeshStats& s) {
  return "vertices=" + std::to_string(s.vertices) + " edges=" + std::to_string(s.edges) +
         " faces=" + std::to_string(s.faces) +
         " boundary_edges=" + std::to_string(s.boundary_edges) +
         " boundary_loops=" + std::to_string(s.boundary_loops) +
         " components=" + std::to_string(s.components) + " closed=" + (s.closed ? "yes" : "no") +
         " manifold=" + (s.manifold ? "yes" : "no") +
         " euler=" + std::to_string(s.euler_characteristic);
}

std::vector<int> face_components(const Polyhedron& mesh, int* count) {
  // Union-find over the faces, joined across every edge with a face on both
  // sides, in edge order (a sequential scan, where a search from face to face
  // jumps around memory); then the components numbered by their first face.
  const int n = static_cast<int>(mesh.n_faces());
  std::vector<int> parent(n);
  for (int f = 0; f < n; ++f) parent[f] = f;
  auto find = [&](int f) {
    while (parent[f] != f) {
      parent[f] = parent[parent[f]];  // path halving
      f = parent[f];
    }
    return f;
  };
  const int edges = static_cast<int>(mesh.n_edges());
  for (int e = 0; e < edges; ++e) {
    const auto eh = mesh.edge_handle(e);
    const int a = mesh.face_handle(mesh.halfedge_handle(eh, 0)).idx(),
              b = mesh.face_handle(mesh.halfedge_handle(eh, 1)).idx();
    if (a < 0 || b < 0) continue;
    // Neighbouring faces are mostly joined already: test the cheap case first.
    if (parent[a] == parent[b]) continue;
    const int ra = find(a), rb = find(b);
    if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);  // the root is the lowest face
  }
  std::vector<int> component(n, -1);
  int components = 0;
  for (int f = 0; f < n; ++f) {
    const int root = find(f);
    if (root == f) component[f] = components++;
    component[f] = component[root];
  }
  if (count) *count = components;
  return component;
}

}  // namespace sightline::meshing
