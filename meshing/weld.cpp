// Welding a face soup into a polyhedron. Steps: 1. merge points within the
// tolerance through a hash grid of cells of that size; 2. drop repeated
// vertices and faces without area (in place); 3. list every use of an edge,
// grouped by edge, and orient: 2-colour the groups across shared edges (a
// shared edge traversed the same way by both faces means one group is
// reversed), then flip each connected component whose signed volume is
// negative; 4. split each vertex where separate fans of faces meet into one
// vertex per fan; 5. build the OpenMesh polyhedron: when every edge is used
// once, or twice in opposite directions, by writing its halfedges directly
// (linear time, no search); otherwise face by face with add_face, giving a
// face its own vertices where an edge would still be non-manifold (three or
// more faces, or two running the same way).
#include "meshing/weld.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <optional>
#include <queue>
#include <span>
#include <unordered_map>

#include "core/big_vector.h"
#include "core/progress.h"

namespace sightline::meshing {

namespace {

struct CellHash {
  std::size_t operator()(const std::array<long long, 3>& c) const {
    std::size_t h = 1469598103934665603ull;
    for (long long v : c) h = (h ^ static_cast<std::size_t>(v)) * 1099511628211ull;
    return h;
  }
};

// Step 1.
std::vector<int> merge_points(const FaceSoup& soup, double tolerance, std::vector<int>& first_of,
                              int& merged) {
  std::unordered_map<std::array<long long, 3>, std::vector<int>, CellHash> grid;
  std::vector<int> vertex_of(soup.points.size());
  // Cell coordinates, clamped so that neither the conversion nor the
  // neighbour offsets can overflow for extreme coordinates.
  auto cell = [&](const glm::dvec3& p) {
    std::array<long long, 3> c;
    for (int k = 0; k < 3; ++k) {
      c[k] = static_cast<long long>(std::clamp(std::floor(p[k] / tolerance), -4e18, 4e18));
    }
    return c;
  };
  for (std::size_t i = 0; i < soup.points.size(); ++i) {
    const glm::dvec3& p = soup.points[i];
    const auto c = cell(p);
    int found = -1;
    for (long long dx = -1; dx <= 1 && found < 0; ++dx) {
      for (long long dy = -1; dy <= 1 && found < 0; ++dy) {
        for (long long dz = -1; dz <= 1 && found < 0; ++dz) {
          const auto it = grid.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == grid.end()) continue;
          for (int v : it->second) {
            if (glm::length(soup.points[first_of[v]] - p) <= tolerance) {
              found = v;
              break;
            }
          }
        }
      }
    }
    if (found < 0) {
      found = static_cast<int>(first_of.size());
      first_of.push_back(static_cast<int>(i));
      grid[c].push_back(found);
    } else {
      ++merged;
    }
    vertex_of[i] = found;
  }
  return vertex_of;
}

glm::dvec3 newell_normal(std::span<const int> face, const std::vector<glm::dvec3>& points) {
  glm::dvec3 n(0.0);
  for (std::size_t i = 0; i < face.size(); ++i) {
    const glm::dvec3& a = points[face[i]];
    const glm::dvec3& b = points[face[(i + 1) % face.size()]];
    n +=
        glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
  }
  return n;
}

// Every use of an edge by a face, grouped by edge: the uses of the edges whose
// lower vertex is v are uses[first[v]..first[v + 1]), sorted by the higher
// vertex and then by corner (a counting sort: linear in the corners). A use is
// the corner where the face's edge starts (corner c runs from its vertex to
// the next corner's).
struct EdgeUse {
  int high;
  int corner;
  int face;
};

class EdgeUses {
 public:
  EdgeUses(const FaceList& faces, std::size_t vertices) : faces_(faces), first_(vertices + 1, 0) {
    auto for_each_use = [&faces](const auto& use) {
      for (std::size_t f = 0; f < faces.size(); ++f) {
        const std::size_t begin = faces.start(f), end = faces.start(f + 1);
        for (std::size_t c = begin; c < end; ++c) {
          const int a = faces.corner(c), b = faces.corner(c + 1 < end ? c + 1 : begin);
          use(std::min(a, b), EdgeUse{std::max(a, b), static_cast<int>(c), static_cast<int>(f)});
        }
      }
    };
    for_each_use([this](int low, const EdgeUse&) { ++first_[low + 1]; });
    std::partial_sum(first_.begin(), first_.end(), first_.begin());
    uses_.resize(faces.corners());  // each written once below
    core::BigVector<std::size_t> at(first_.begin(), first_.end() - 1);
    for_each_use([&](int low, const EdgeUse& use) { uses_[at[low]++] = use; });
    // Each bucket in corner order already; a stable sort by the higher vertex.
    for (std::size_t v = 0; v + 1 < first_.size(); ++v) {
      const auto begin = uses_.begin() + first_[v], end = uses_.begin() + first_[v + 1];
      auto by_high = [](const EdgeUse& a, const EdgeUse& b) { return a.high < b.high; };
      if (end - begin <= 16) {
        for (auto i = begin; i != end; ++i)  // insertion sort: buckets are small
          for (auto j = i; j != begin && by_high(*j, *(j - 1)); --j) std::iter_swap(j, j - 1);
      } else {
        std::stable_sort(begin, end, by_high);
      }
    }
  }

  // Calls visit(low, high, uses) for every edge.
  template <class Visit>
  void for_each_edge(const Visit& visit) const {
    for (std::size_t v = 0; v + 1 < first_.size(); ++v) {
      for (std::size_t i = first_[v], end = first_[v + 1]; i < end;) {
        std::size_t j = i + 1;
        while (j < end && uses_[j].high == uses_[i].high) ++j;
        visit(static_cast<int>(v), uses_[i].high,
              std::span<const EdgeUse>(uses_.data() + i, j - i));
        i = j;
      }
    }
  }
  // Calls visit(low, high, first, second) for each edge used by exactly two faces.
  template <class Visit>
  void for_each_shared_edge(const Visit& visit) const {
    for_each_edge([&visit](int low, int high, std::span<const EdgeUse> uses) {
      if (uses.size() == 2) visit(low, high, uses[0], uses[1]);
    });
  }
  // Whether the use runs from its lower vertex to its higher one.
  bool forward(const EdgeUse& use) const { return faces_.corner(use.corner) < use.high; }
  // The corner after the use's corner in its face.
  int next_corner(const EdgeUse& use) const {
    const auto c = static_cast<std::size_t>(use.corner) + 1;
    return static_cast<int>(c < faces_.start(use.face + 1) ? c : faces_.start(use.face));
  }

 private:
  const FaceList& faces_;
  core::BigVector<std::size_t> first_;
  core::BigBuffer<EdgeUse> uses_;
};

// Step 5 for a mesh whose every edge is used by one face, or by two faces in
// opposite directions, and whose every vertex is one fan (step 4 made it so):
// each corner's halfedge (the corner's edge as its face runs it), into `link`
// (its old contents are scratch). Edges are numbered in the order of their
// first corner, each running as that corner's face runs, as OpenMesh's
// add_face would make them. Returns the number of edges.
int number_halfedges(const EdgeUses& uses, core::BigBuffer<int>& link) {
  // First the corner across each corner's edge (-2 - that corner, or -1 at
  // the boundary), then the corner's halfedge.
  std::fill(link.begin(), link.end(), -1);
  uses.for_each_shared_edge([&link](int, int, const EdgeUse& a, const EdgeUse& b) {
    link[a.corner] = -2 - b.corner;
    link[b.corner] = -2 - a.corner;
  });
  int edges = 0;
  for (std::size_t c = 0; c < link.size(); ++c) {
    if (link[c] >= 0) continue;
    const int across = link[c];
    link[c] = 2 * edges;
    if (across <= -2) link[-2 - across] = 2 * edges + 1;
    ++edges;
  }
  return edges;
}

// The halfedge structure written directly from number_halfedges' numbering;
// a boundary vertex's halfedge is its one boundary halfedge out.
void build_halfedges(Polyhedron& mesh, const FaceList& faces, const core::BigBuffer<int>& link,
                     int edges, const core::BigVector<int>& handle) {
  using H = Polyhedron::HalfedgeHandle;
  using V = Polyhedron::VertexHandle;
  mesh.resize(mesh.n_vertices(), edges, faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const Polyhedron::FaceHandle fh(static_cast<int>(f));
    const std::size_t begin = faces.start(f), end = faces.start(f + 1);
    mesh.set_halfedge_handle(fh, H(link[end - 1]));  // its vertices then start at the first
    for (std::size_t c = begin; c < end; ++c) {
      const std::size_t next = c + 1 < end ? c + 1 : begin;
      const H h(link[c]);
      mesh.set_vertex_handle(h, V(handle[faces.corner(next)]));
      mesh.set_face_handle(h, fh);
      mesh.set_next_halfedge_handle(h, H(link[next]));
      mesh.set_halfedge_handle(V(handle[faces.corner(c)]), h);
    }
  }
  // The boundary: the halfedges without a face, each out of the vertex its
  // inner twin runs to.
  for (int e = 0; e < edges; ++e) {
    const H inner(2 * e), outer(2 * e + 1);
    if (!mesh.is_boundary(outer)) continue;
    mesh.set_vertex_handle(outer, mesh.to_vertex_handle(mesh.prev_halfedge_handle(inner)));
    mesh.set_halfedge_handle(mesh.to_vertex_handle(inner), outer);
  }
  for (int e = 0; e < edges; ++e) {
    const H outer(2 * e + 1);
    if (mesh.is_boundary(outer))
      mesh.set_next_halfedge_handle(outer, mesh.halfedge_handle(mesh.to_vertex_handle(outer)));
  }
}

// Step 5 otherwise: OpenMesh's add_face face by face; a face it refuses (an
// edge of three or more faces, or two faces running one way) is added with
// vertices of its own.
void add_faces(Polyhedron& mesh, const FaceList& faces, const core::BigVector<int>& handle,
               const std::vector<glm::dvec3>& points, const std::vector<glm::dvec3>& normals,
               int& split_faces) {
  const bool errors_were_enabled = omerr().is_enabled();
  omerr().disable();  // add_face reports refused faces on stderr; they are handled here
  std::vector<Polyhedron::VertexHandle> fh;
  for (const auto face : faces) {
    fh.clear();
    for (int v : face) fh.push_back(Polyhedron::VertexHandle(handle[v]));
    if (mesh.add_face(fh).is_valid()) continue;
    ++split_faces;
    for (std::size_t i = 0; i < face.size(); ++i) {
      fh[i] = mesh.add_vertex(to_openmesh(points[face[i]]));
      const double length = normals.empty() ? 0.0 : glm::length(normals[face[i]]);
      mesh.set_normal(fh[i], length > 0.0 ? to_openmesh(normals[face[i]] / length) : kNoNormal);
    }
    mesh.add_face(fh);
  }
  if (errors_were_enabled) omerr().enable();
}

// Step 2 for one face: its corners become its distinct vertices, written over
// it (a subsequence of the corners). Returns how many stay, or 0 when the
// face is unusable: fewer than 3 vertices, a vertex visited twice (a pinched
// polygon), or no area.
std::size_t clean_face(std::span<int> face, const std::vector<int>& vertex_of,
                       const std::vector<glm::dvec3>& points, double area_epsilon,
                       std::vector<int>& scratch) {
  std::size_t n = 0;
  for (int i : face) {
    const int v = vertex_of.empty() ? i : vertex_of[i];
    if (n == 0 || face[n - 1] != v) face[n++] = v;
  }
  while (n > 1 && face[0] == face[n - 1]) --n;
  const std::span<int> cleaned = face.first(n);
  bool repeated = false;
  if (n <= 8) {
    for (std::size_t i = 0; i < n && !repeated; ++i)
      for (std::size_t j = i + 1; j < n; ++j)
        if (cleaned[i] == cleaned[j]) {
          repeated = true;
          break;
        }
  } else {
    scratch.assign(cleaned.begin(), cleaned.end());
    std::sort(scratch.begin(), scratch.end());
    repeated = std::adjacent_find(scratch.begin(), scratch.end()) != scratch.end();
  }
  if (n < 3 || repeated || glm::length(newell_normal(cleaned, points)) <= area_epsilon) return 0;
  return n;
}

// Step 3: which groups to reverse (1) so that neighbours agree and each
// connected component encloses a positive signed volume. A shared edge
// between two groups traversed the same way by both faces means one of them
// is reversed (parity 1).
std::vector<int> orientation_flips(const FaceList& faces, const std::vector<int>& groups,
                                   int group_count, const EdgeUses& uses,
                                   const std::vector<glm::dvec3>& points) {
  std::vector<int> flip(group_count, 0);
  std::vector<std::vector<std::pair<int, int>>> links(group_count);  // (other group, parity)
  uses.for_each_shared_edge([&](int, int, const EdgeUse& e1, const EdgeUse& e2) {
    const int g1 = groups[e1.face], g2 = groups[e2.face];
    if (g1 == g2) return;
    const int parity = uses.forward(e1) == uses.forward(e2) ? 1 : 0;
    links[g1].push_back({g2, parity});
    links[g2].push_back({g1, parity});
  });
  std::vector<int> component(group_count, -1);
  int components = 0;
  for (int start = 0; start < group_count; ++start) {
    if (component[start] >= 0) continue;
    std::queue<int> queue;
    queue.push(start);
    component[start] = components;
    while (!queue.empty()) {
      const int g = queue.front();
      queue.pop();
      for (const auto& [other, parity] : links[g]) {
        if (component[other] >= 0) continue;
        component[other] = components;
        flip[other] = flip[g] ^ parity;
        queue.push(other);
      }
    }
    ++components;
  }
  // Signed volume of each component about its centroid.
  std::vector<glm::dvec3> centroid(components, glm::dvec3(0.0));
  std::vector<double> weight(components, 0.0);
  for (std::size_t f = 0; f < faces.size(); ++f) {
    for (int v : faces[f]) {
      centroid[component[groups[f]]] += points[v];
      weight[component[groups[f]]] += 1.0;
    }
  }
  for (int c = 0; c < components; ++c) {
    if (weight[c] > 0) centroid[c] /= weight[c];
  }
  std::vector<double> volume(components, 0.0);
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const int c = component[groups[f]];
    const auto face = faces[f];
    const glm::dvec3 o = centroid[c];
    double v = 0.0;
    for (std::size_t i = 1; i + 1 < face.size(); ++i) {
      v += glm::dot(points[face[0]] - o, glm::cross(points[face[i]] - o, points[face[i + 1]] - o));
    }
    volume[c] += flip[groups[f]] ? -v : v;
  }
  for (int g = 0; g < group_count; ++g) {
    if (volume[component[g]] < 0.0) flip[g] ^= 1;
  }
  return flip;
}

// Step 4: a vertex where separate fans of faces meet (the teapot's handle
// touches its body at one control point) becomes one vertex per fan. Each
// corner (a face at one of its vertices) joins the corners of the same vertex
// across every edge of two faces; the classes are the fans. `parent` is one
// int per corner of scratch. Returns whether every edge is used once, or
// twice in opposite directions (step 5's direct build).
bool split_fans(FaceList& faces, const EdgeUses& uses, std::vector<glm::dvec3>& points,
                std::vector<glm::dvec3>& normals, core::BigBuffer<int>& parent,
                int& split_vertices) {
  bool manifold = true;
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&parent](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  uses.for_each_edge([&](int, int, std::span<const EdgeUse> edge) {
    if (edge.size() > 2 || (edge.size() == 2 && uses.forward(edge[0]) == uses.forward(edge[1])))
      manifold = false;
    if (edge.size() != 2) return;
    // Each use's corners at the edge's two ends: its own and the next.
    const int a0 = edge[0].corner, b0 = uses.next_corner(edge[0]);
    const int a1 = edge[1].corner, b1 = uses.next_corner(edge[1]);
    const bool same_start = faces.corner(a0) == faces.corner(a1);
    parent[find(a0)] = find(same_start ? a1 : b1);
    parent[find(b0)] = find(same_start ? b1 : a1);
  });
  core::BigVector<int> fan_of_vertex(points.size(), -1);  // the first fan's root keeps the vertex
  std::unordered_map<int, int> copy_of_fan;
  for (std::size_t c = 0; c < faces.corners(); ++c) {
    int& v = faces.corner(c);
    const int root = find(static_cast<int>(c));
    if (fan_of_vertex[v] < 0) fan_of_vertex[v] = root;
    if (fan_of_vertex[v] == root) continue;
    auto [it, inserted] = copy_of_fan.emplace(root, static_cast<int>(points.size()));
    if (inserted) {
      points.push_back(points[v]);
      if (!normals.empty()) normals.push_back(normals[v]);
      ++split_vertices;
    }
    v = it->second;
  }
  return manifold;
}

// Step 5: the used vertices in order (a vertex only dropped faces used is left
// out), then the faces: the halfedges written directly for a manifold mesh,
// add_face otherwise. `uses` is released before the mesh takes its memory;
// `scratch` is one int per corner.
Polyhedron build_polyhedron(const FaceList& faces, std::optional<EdgeUses>& uses, bool manifold,
                            const std::vector<glm::dvec3>& points,
                            const std::vector<glm::dvec3>& normals, core::BigBuffer<int>& scratch,
                            core::BigVector<int>& handle, int& split_faces) {
  Polyhedron mesh;
  mesh.request_vertex_normals();
  mesh.request_face_normals();
  core::BigVector<char> is_used(points.size(), 0);
  for (std::size_t c = 0; c < faces.corners(); ++c) is_used[faces.corner(c)] = 1;
  handle.assign(points.size(), -1);
  int used = 0;
  for (std::size_t v = 0; v < points.size(); ++v) {
    if (is_used[v]) handle[v] = used++;
  }
  core::BigBuffer<int>& link = scratch;
  const int edges = manifold ? number_halfedges(*uses, link)
                             : static_cast<int>(faces.corners() / 2 + faces.corners() / 8);
  if (manifold) uses.reset();
  reserve_polyhedron(mesh, used, edges, faces.size());
  mesh.resize(used, 0, 0);
  for (std::size_t v = 0; v < points.size(); ++v) {
    if (handle[v] < 0) continue;
    const Polyhedron::VertexHandle vh(handle[v]);
    mesh.set_point(vh, to_openmesh(points[v]));
    const double length = normals.empty() ? 0.0 : glm::length(normals[v]);
    mesh.set_normal(vh, length > 0.0 ? to_openmesh(normals[v] / length) : kNoNormal);
  }
  if (manifold)
    build_halfedges(mesh, faces, link, edges, handle);
  else
    add_faces(mesh, faces, handle, points, normals, split_faces);
  return mesh;
}

}  // namespace

Polyhedron weld(FaceSoup soup, const WeldOptions& options, WeldReport* report) {
  WeldReport local;
  WeldReport& r = report ? *report : local;
  r = {};
  core::ProgressTask progress("building the mesh", 6.0);  // steps 1-5 and the normals
  glm::dvec3 lo(INFINITY), hi(-INFINITY);
  for (const auto& p : soup.points) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const double diagonal = soup.points.empty() ? 1.0 : glm::length(hi - lo);
  double tolerance = options.tolerance > 0.0 ? options.tolerance : 1e-9 * diagonal;
  if (!(tolerance > 0.0)) tolerance = 1e-12;
  // Coordinates near the limits of double overflow the diagonal.
  if (!std::isfinite(tolerance)) tolerance = std::numeric_limits<double>::max() / 16;
  // The group whose flips each point's normal follows, before step 2 rewrites the faces.
  std::vector<int> group_of_point;
  if (!soup.normals.empty()) {
    group_of_point.assign(soup.points.size(), -1);
    for (std::size_t f = 0; f < soup.faces.size(); ++f) {
      for (int i : soup.faces[f]) group_of_point[i] = soup.groups.empty() ? 0 : soup.groups[f];
    }
  }
  // Step 1 (without merging, the points are the soup's).
  std::vector<int> vertex_of;
  std::vector<glm::dvec3> points;
  if (options.merge) {
    std::vector<int> first_of;
    vertex_of = merge_points(soup, tolerance, first_of, r.merged_points);
    points.resize(first_of.size());
    for (std::size_t v = 0; v < first_of.size(); ++v) points[v] = soup.points[first_of[v]];
  } else {
    points = std::move(soup.points);
  }
  progress.advance();
  // Step 2, in place.
  double area_epsilon = 1e-14 * diagonal * diagonal;
  if (!std::isfinite(area_epsilon)) area_epsilon = std::numeric_limits<double>::max();
  FaceList& faces = soup.faces;
  std::vector<int> groups;  // per kept face, when the soup has groups
  groups.reserve(soup.groups.empty() ? 0 : faces.size());
  std::vector<int> scratch;
  faces.filter([&](std::size_t f, std::span<int> face) {
    const std::size_t n = clean_face(face, vertex_of, points, area_epsilon, scratch);
    if (n == 0) ++r.degenerate_faces;
    if (n > 0 && !soup.groups.empty()) groups.push_back(soup.groups[f]);
    return n;
  });
  progress.advance();
  // Step 3.
  std::optional<EdgeUses> uses(std::in_place, faces, points.size());
  int group_count = 0;
  for (int g : groups) group_count = std::max(group_count, g + 1);
  std::vector<int> flip(group_count, 0);
  if (options.orient && !soup.groups.empty()) {
    flip = orientation_flips(faces, groups, group_count, *uses, points);
    for (int g = 0; g < group_count; ++g) r.flipped_groups += flip[g];
    for (std::size_t f = 0; f < faces.size(); ++f) {
      if (flip[groups[f]]) std::reverse(faces[f].begin(), faces[f].end());
    }
    if (r.flipped_groups > 0) uses.emplace(faces, points.size());  // corners moved
  }
  // Vertex normals: the welded surface normals, flipped with their group (or
  // none, for OpenMesh to compute).
  std::vector<glm::dvec3> normals(soup.normals.empty() ? 0 : points.size(), glm::dvec3(0.0));
  for (std::size_t i = 0; i < soup.normals.size(); ++i) {
    const int g = group_of_point[i];
    if (g < 0) continue;
    const double sign = (g < group_count && flip[g]) ? -1.0 : 1.0;
    normals[vertex_of.empty() ? i : vertex_of[i]] += sign * soup.normals[i];
  }
  progress.advance();
  // Step 4 (its union-find memory then step 5's halfedge of each corner).
  core::BigBuffer<int> per_corner(faces.corners());
  const bool manifold = split_fans(faces, *uses, points, normals, per_corner, r.split_vertices);
  progress.advance();
  // Step 5.
  core::BigVector<int> handle;
  Polyhedron mesh =
      build_polyhedron(faces, uses, manifold, points, normals, per_corner, handle, r.split_faces);
  if (options.map_points) {
    r.vertex_of_point.assign(vertex_of.empty() ? points.size() : vertex_of.size(), -1);
    for (std::size_t i = 0; i < r.vertex_of_point.size(); ++i)
      r.vertex_of_point[i] = handle[vertex_of.empty() ? i : vertex_of[i]];
  }
  progress.advance();
  update_normals(
      mesh, soup.normals.empty() ? NormalsToUpdate::faces_and_vertices : NormalsToUpdate::faces);
  progress.advance();
  return mesh;
}

}  // namespace sightline::meshing
