#include "meshing/mesh_stats.h"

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
  std::vector<int> component(mesh.n_faces(), -1);
  std::vector<int> stack;
  int components = 0;
  for (auto seed : mesh.faces()) {
    if (component[seed.idx()] >= 0) continue;
    component[seed.idx()] = components;
    stack.push_back(seed.idx());
    while (!stack.empty()) {
      const auto f = mesh.face_handle(stack.back());
      stack.pop_back();
      for (auto h : mesh.fh_range(f)) {
        const auto o = h.opp();
        if (o.is_boundary()) continue;
        const int g = o.face().idx();
        if (component[g] < 0) {
          component[g] = components;
          stack.push_back(g);
        }
      }
    }
    ++components;
  }
  if (count) *count = components;
  return component;
}

}  // namespace sightline::meshing
