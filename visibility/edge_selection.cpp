#include "visibility/edge_selection.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

#include <tbb/parallel_for.h>

#include "meshing/plane_equation.h"

namespace sightline::visibility {

namespace {

using meshing::Polyhedron;

// Coincident edges (the same two end points in either order) are one edge.
struct EdgeKey {
  glm::dvec3 lo, hi;
  bool operator==(const EdgeKey&) const = default;
};
struct EdgeKeyHash {
  std::size_t operator()(const EdgeKey& k) const {
    std::size_t h = 1469598103934665603ull;
    for (double d : {k.lo.x, k.lo.y, k.lo.z, k.hi.x, k.hi.y, k.hi.z}) {
      h ^= std::hash<double>()(d);
      h *= 1099511628211ull;
    }
    return h;
  }
};
bool less(const glm::dvec3& a, const glm::dvec3& b) {
  return a.x != b.x ? a.x < b.x : a.y != b.y ? a.y < b.y : a.z < b.z;
}
EdgeKey key_of(const glm::dvec3& a, const glm::dvec3& b) {
  return less(a, b) ? EdgeKey{a, b} : EdgeKey{b, a};
}

// Orders the edges in chains through the vertices where exactly two of them
// meet (walking from the other vertices first, then around closed loops),
// turning edges to run along their chain.
std::vector<WorldSegment> chain_edges(std::vector<WorldSegment> edges, std::size_t vertices) {
  std::vector<std::uint32_t> start(vertices + 1, 0);
  for (const auto& e : edges) {
    ++start[e.vertex_a + 1];
    ++start[e.vertex_b + 1];
  }
  for (std::size_t v = 0; v < vertices; ++v) start[v + 1] += start[v];
  std::vector<std::uint32_t> incident(start.back());
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::uint32_t i = 0; i < edges.size(); ++i) {
      incident[fill[edges[i].vertex_a]++] = i;
      incident[fill[edges[i].vertex_b]++] = i;
    }
  }
  auto degree = [&](int v) { return start[v + 1] - start[v]; };
  // The chain order as positions into `edges`, with per position whether the
  // edge runs backwards and whether it continues the one before; then the
  // permutation is applied in place (no second copy of the edges).
  const std::size_t n = edges.size();
  std::vector<char> used(n, 0), reversed(n, 0), continues(n, 0);
  std::vector<std::uint32_t> order;
  order.reserve(n);
  auto walk = [&](std::uint32_t first, int from) {
    std::uint32_t i = first;
    int v = from;
    bool joined = false;
    for (;;) {
      used[i] = 1;
      const bool back = edges[i].vertex_a != v;
      reversed[order.size()] = back;
      continues[order.size()] = joined;
      order.push_back(i);
      v = back ? edges[i].vertex_a : edges[i].vertex_b;
      if (degree(v) != 2) return;
      const std::uint32_t* next = &incident[start[v]];
      const std::uint32_t j = next[0] == i ? next[1] : next[0];
      if (used[j]) return;
      i = j;
      joined = true;
    }
  };
  for (std::uint32_t i = 0; i < n; ++i) {
    if (used[i]) continue;
    if (degree(edges[i].vertex_a) != 2)
      walk(i, edges[i].vertex_a);
    else if (degree(edges[i].vertex_b) != 2)
      walk(i, edges[i].vertex_b);
  }
  for (std::uint32_t i = 0; i < n; ++i)
    if (!used[i]) walk(i, edges[i].vertex_a);
  // edges[k] = old edges[order[k]], cycle by cycle.
  std::vector<char> placed(n, 0);
  for (std::size_t k = 0; k < n; ++k) {
    if (placed[k]) continue;
    const WorldSegment first = edges[k];
    std::size_t j = k;
    while (order[j] != k) {
      edges[j] = edges[order[j]];
      placed[j] = 1;
      j = order[j];
    }
    edges[j] = first;
    placed[j] = 1;
  }
  for (std::size_t k = 0; k < n; ++k) {
    WorldSegment& e = edges[k];
    if (reversed[k]) {
      std::swap(e.a, e.b);
      std::swap(e.vertex_a, e.vertex_b);
    }
    e.continues = continues[k];
  }
  return edges;
}

}  // namespace

glm::dvec3 face_normal(const meshing::Polyhedron& mesh, meshing::Polyhedron::FaceHandle f,
                       glm::dvec3* centroid) {
  // Newell's sums (meshing::newell_plane) over the face's corners in the
  // order fv_range gives them (the target of the face's halfedge first),
  // walked through the halfedges directly: the same sums, term for term.
  auto newell = [](glm::dvec3& n, const glm::dvec3& p, const glm::dvec3& q) {
    n.x += (p.y - q.y) * (p.z + q.z);
    n.y += (p.z - q.z) * (p.x + q.x);
    n.z += (p.x - q.x) * (p.y + q.y);
  };
  const auto start = mesh.halfedge_handle(f);
  auto h = start;
  const glm::dvec3 first = meshing::to_glm(mesh.point(mesh.to_vertex_handle(h)));
  glm::dvec3 previous = first, sum = first, n(0.0);
  int count = 1;
  for (h = mesh.next_halfedge_handle(h); h != start; h = mesh.next_halfedge_handle(h)) {
    const glm::dvec3 p = meshing::to_glm(mesh.point(mesh.to_vertex_handle(h)));
    newell(n, previous, p);
    sum += p;
    previous = p;
    ++count;
  }
  newell(n, previous, first);
  if (centroid) *centroid = sum / double(count);
  return n;
}

std::string_view edge_kind_name(EdgeKind kind) {
  switch (kind) {
    case EdgeKind::boundary:
      return "boundary";
    case EdgeKind::non_manifold:
      return "non-manifold";
    case EdgeKind::silhouette:
      return "silhouette";
    case EdgeKind::crease:
      return "crease";
    case EdgeKind::smooth:
      return "edge";
    case EdgeKind::curve:
      return "curve";
    case EdgeKind::contour:
      return "contour";
    case EdgeKind::iso:
      return "iso";
    case EdgeKind::intersection:
      return "intersection";
    case EdgeKind::hatch:
      return "hatch";
  }
  return "edge";
}

Facing facing_of(const glm::dvec3& normal, const glm::dvec3& centroid, const View& view) {
  // The cosine f / (|normal| |eye - centroid|) against 1e-12, compared
  // squared (no roots, no divisions: this runs for every face of every frame)
  // wherever the squares neither overflow nor underflow.
  const double f = view.facing(centroid, normal);
  const bool perspective = view.camera.projection == Projection::perspective;
  const glm::dvec3 to_eye = view.camera.eye - centroid;
  const double scale = glm::dot(normal, normal) * (perspective ? glm::dot(to_eye, to_eye) : 1.0);
  if (scale > 1e-280 && scale < 1e280) {  // |f| <= sqrt(scale): f * f stays finite
    if (!(f * f > 1e-24 * scale)) return Facing::edge_on;
    return f > 0.0 ? Facing::front : Facing::back;
  }
  const double length = glm::length(normal);
  if (!(length > 0.0)) return Facing::edge_on;
  double cosine = f / length;
  if (perspective) {
    const double d = glm::length(to_eye);
    cosine = d > 0.0 ? cosine / d : 0.0;
  }
  if (cosine > 1e-12) return Facing::front;
  if (cosine < -1e-12) return Facing::back;
  return Facing::edge_on;
}

std::vector<Facing> face_facing(const Polyhedron& mesh, const View& view) {
  std::vector<Facing> facing(mesh.n_faces(), Facing::edge_on);
  tbb::parallel_for(std::size_t{0}, mesh.n_faces(), [&](std::size_t i) {
    const auto f = mesh.face_handle(int(i));
    glm::dvec3 c;
    const glm::dvec3 n = face_normal(mesh, f, &c);
    facing[i] = facing_of(n, c, view);
  });
  return facing;
}

std::vector<WorldSegment> select_edges(const Polyhedron& mesh, std::span<const Facing> facing,
                                       const EdgeSelectionOptions& options) {
  const double crease_cos = std::cos(glm::radians(options.crease_angle));
  // Boundary edges that coincide with another edge are where a welded mesh
  // split a non-manifold edge: gather the faces of each such group.
  struct Group {
    int first_edge = -1;  // index in `out` of the edge drawn for the group
    int count = 0;
    bool any_front = false;
  };
  std::unordered_map<EdgeKey, Group, EdgeKeyHash> boundary_groups;
  for (auto e : mesh.edges()) {
    if (!e.is_boundary()) continue;
    auto h = e.h0().is_boundary() ? e.h1() : e.h0();
    const EdgeKey k =
        key_of(meshing::to_glm(mesh.point(h.from())), meshing::to_glm(mesh.point(h.to())));
    boundary_groups[k].count++;
  }
  std::vector<glm::vec3> normals(mesh.n_faces());  // unit; float is ample for an angle
  for (auto f : mesh.faces()) {
    const glm::dvec3 n = face_normal(mesh, f, nullptr);
    const double length = glm::length(n);
    normals[f.idx()] = length > 0.0 ? glm::vec3(n / length) : glm::vec3(0.0f);
  }

  std::vector<WorldSegment> out;
  for (auto e : mesh.edges()) {
    const auto h0 = e.h0(), h1 = e.h1();
    const glm::dvec3 a = meshing::to_glm(mesh.point(h0.from()));
    const glm::dvec3 b = meshing::to_glm(mesh.point(h0.to()));
    const int va = h0.from().idx(), vb = h0.to().idx();
    if (e.is_boundary()) {
      const auto h = h0.is_boundary() ? h1 : h0;
      const int f = h.face().idx();
      auto it = boundary_groups.find(key_of(a, b));
      if (it != boundary_groups.end() && it->second.count > 1) {
        Group& g = it->second;
        const bool front = facing[f] != Facing::back;
        if (g.first_edge < 0) {
          g.first_edge = static_cast<int>(out.size());
          out.push_back({a, b, EdgeKind::non_manifold, f, -1, va, vb, false});
        } else if (out[g.first_edge].face1 < 0) {
          out[g.first_edge].face1 = f;
        }
        g.any_front = g.any_front || front;
        continue;
      }
      out.push_back({a, b, EdgeKind::boundary, f, -1, va, vb, false});
      continue;
    }
    const int f0 = h0.face().idx(), f1 = h1.face().idx();
    const Facing s0 = facing[f0], s1 = facing[f1];
    if (s0 == Facing::back && s1 == Facing::back) continue;
    EdgeKind kind = EdgeKind::smooth;
    if (s0 != s1) {
      kind = EdgeKind::silhouette;
    } else {
      const bool both = normals[f0] != glm::vec3(0.0f) && normals[f1] != glm::vec3(0.0f);
      const double c = both ? glm::dot(glm::dvec3(normals[f0]), glm::dvec3(normals[f1])) : 1.0;
      if (c < crease_cos) kind = EdgeKind::crease;
    }
    if (kind == EdgeKind::smooth && !options.all_edges) continue;
    out.push_back({a, b, kind, f0, f1, va, vb, false});
  }
  // A non-manifold edge whose faces all turn away is not drawn.
  std::vector<char> drop(out.size(), 0);
  for (const auto& [key, g] : boundary_groups)
    if (g.first_edge >= 0 && !g.any_front) drop[g.first_edge] = 1;
  std::size_t w = 0;
  for (std::size_t i = 0; i < out.size(); ++i)
    if (!drop[i]) out[w++] = out[i];
  out.resize(w);
  return chain_edges(std::move(out), mesh.n_vertices());
}

}  // namespace sightline::visibility
