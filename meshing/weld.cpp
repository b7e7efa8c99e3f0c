// Welding a face soup into a polyhedron. Steps: 1. merge points within the
// tolerance through a hash grid of cells of that size; 2. drop repeated
// vertices and faces without area; 3. orient: 2-colour the groups across
// shared edges (a shared edge traversed the same way by both faces means one
// group is reversed), then flip each connected component whose signed volume
// is negative; 4. split each vertex where separate fans of faces meet into one
// vertex per fan; 5. build the OpenMesh polyhedron, giving a face its own
// vertices where an edge would still be non-manifold (three or more faces).
#include "meshing/weld.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <queue>
#include <span>
#include <unordered_map>

#include <tbb/parallel_sort.h>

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

// Faces as one array of corners with offsets: no allocation per face.
class FaceList {
 public:
  void reserve(std::size_t faces, std::size_t corners) {
    start_.reserve(faces + 1);
    index_.reserve(corners);
  }
  void add(std::span<const int> face) {
    index_.insert(index_.end(), face.begin(), face.end());
    start_.push_back(index_.size());
  }
  std::size_t size() const { return start_.size() - 1; }
  std::size_t corners() const { return index_.size(); }
  std::span<int> operator[](std::size_t f) {
    return {index_.data() + start_[f], start_[f + 1] - start_[f]};
  }
  std::span<const int> operator[](std::size_t f) const {
    return {index_.data() + start_[f], start_[f + 1] - start_[f]};
  }
  struct Iterator {
    const FaceList* list;
    std::size_t f;
    std::span<const int> operator*() const { return (*list)[f]; }
    Iterator& operator++() {
      ++f;
      return *this;
    }
    bool operator!=(const Iterator& o) const { return f != o.f; }
  };
  Iterator begin() const { return {this, 0}; }
  Iterator end() const { return {this, size()}; }

 private:
  std::vector<int> index_;
  std::vector<std::size_t> start_{0};
};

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

}  // namespace

Polyhedron weld(const FaceSoup& soup, const WeldOptions& options, WeldReport* report) {
  WeldReport local;
  WeldReport& r = report ? *report : local;
  r = {};
  glm::dvec3 lo(INFINITY), hi(-INFINITY);
  for (const auto& p : soup.points) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const double diagonal = soup.points.empty() ? 1.0 : glm::length(hi - lo);
  double tolerance = options.tolerance > 0.0 ? options.tolerance : 1e-9 * diagonal;
  if (!(tolerance > 0.0)) tolerance = 1e-12;
  // Coordinates near the limits of double overflow the diagonal.
  if (!std::isfinite(tolerance)) tolerance = std::numeric_limits<double>::max() / 16;
  // Step 1.
  std::vector<int> first_of;
  std::vector<int> vertex_of;
  if (options.merge) {
    vertex_of = merge_points(soup, tolerance, first_of, r.merged_points);
  } else {
    vertex_of.resize(soup.points.size());
    std::iota(vertex_of.begin(), vertex_of.end(), 0);
    first_of = vertex_of;
  }
  std::vector<glm::dvec3> points(first_of.size());
  for (std::size_t v = 0; v < first_of.size(); ++v) points[v] = soup.points[first_of[v]];
  // Step 2.
  double area_epsilon = 1e-14 * diagonal * diagonal;
  if (!std::isfinite(area_epsilon)) area_epsilon = std::numeric_limits<double>::max();
  FaceList faces;
  std::vector<int> groups;
  std::vector<int> source_face;
  {
    std::size_t corners = 0;
    for (const auto& face : soup.faces) corners += face.size();
    faces.reserve(soup.faces.size(), corners);
  }
  groups.reserve(soup.faces.size());
  source_face.reserve(soup.faces.size());
  std::vector<int> sorted, cleaned;
  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    cleaned.clear();
    for (int i : soup.faces[f]) {
      const int v = vertex_of[i];
      if (cleaned.empty() || cleaned.back() != v) cleaned.push_back(v);
    }
    while (cleaned.size() > 1 && cleaned.front() == cleaned.back()) cleaned.pop_back();
    // A vertex visited twice (a pinched polygon) also makes the face unusable.
    bool repeated = false;
    if (cleaned.size() <= 8) {
      for (std::size_t i = 0; i < cleaned.size() && !repeated; ++i)
        for (std::size_t j = i + 1; j < cleaned.size(); ++j)
          if (cleaned[i] == cleaned[j]) {
            repeated = true;
            break;
          }
    } else {
      sorted.assign(cleaned.begin(), cleaned.end());
      std::sort(sorted.begin(), sorted.end());
      repeated = std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end();
    }
    if (cleaned.size() < 3 || repeated ||
        glm::length(newell_normal(cleaned, points)) <= area_epsilon) {
      ++r.degenerate_faces;
      continue;
    }
    faces.add(cleaned);
    groups.push_back(soup.groups.empty() ? 0 : soup.groups[f]);
    source_face.push_back(static_cast<int>(f));
  }
  // Step 3. Every use of an edge, sorted so that the uses of one edge are
  // adjacent: (key = min << 32 | max, face, forward).
  struct EdgeUse {
    std::uint64_t key;
    int face;
    bool forward;
    bool operator<(const EdgeUse& o) const { return key < o.key; }
  };
  std::vector<EdgeUse> uses;
  uses.reserve(faces.corners());
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const auto face = faces[f];
    for (std::size_t i = 0; i < face.size(); ++i) {
      const auto a = static_cast<std::uint32_t>(face[i]);
      const auto b = static_cast<std::uint32_t>(face[(i + 1) % face.size()]);
      uses.push_back({static_cast<std::uint64_t>(std::min(a, b)) << 32 | std::max(a, b),
                      static_cast<int>(f), a < b});
    }
  }
  tbb::parallel_sort(uses.begin(), uses.end());
  // Calls visit(first, second) for each edge used by exactly two faces.
  auto for_each_manifold_edge = [&uses](const auto& visit) {
    for (std::size_t i = 0; i < uses.size();) {
      std::size_t j = i;
      while (j < uses.size() && uses[j].key == uses[i].key) ++j;
      if (j - i == 2) visit(uses[i], uses[i + 1]);
      i = j;
    }
  };
  int group_count = 0;
  for (int g : groups) group_count = std::max(group_count, g + 1);
  std::vector<int> flip(group_count, 0);
  if (options.orient && !soup.groups.empty()) {
    // Shared edges between different groups, with parity 1 where both faces
    // traverse the edge the same way (one of the groups must be reversed).
    std::vector<std::vector<std::pair<int, int>>> links(group_count);  // (other group, parity)
    for_each_manifold_edge([&](const EdgeUse& e1, const EdgeUse& e2) {
      const int g1 = groups[e1.face], g2 = groups[e2.face];
      if (g1 == g2) return;
      const int parity = e1.forward == e2.forward ? 1 : 0;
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
        v +=
            glm::dot(points[face[0]] - o, glm::cross(points[face[i]] - o, points[face[i + 1]] - o));
      }
      volume[c] += flip[groups[f]] ? -v : v;
    }
    for (int g = 0; g < group_count; ++g) {
      if (volume[component[g]] < 0.0) flip[g] ^= 1;
      r.flipped_groups += flip[g];
    }
    for (std::size_t f = 0; f < faces.size(); ++f) {
      if (flip[groups[f]]) std::reverse(faces[f].begin(), faces[f].end());
    }
  }
  // Vertex normals: the welded surface normals, flipped with their group.
  std::vector<glm::dvec3> normals(points.size(), glm::dvec3(0.0));
  if (!soup.normals.empty()) {
    std::vector<int> group_of_point(soup.points.size(), -1);
    for (std::size_t f = 0; f < soup.faces.size(); ++f) {
      for (int i : soup.faces[f]) group_of_point[i] = soup.groups.empty() ? 0 : soup.groups[f];
    }
    for (std::size_t i = 0; i < soup.points.size(); ++i) {
      const int g = group_of_point[i];
      if (g < 0) continue;
      const double sign = (g < group_count && flip[g]) ? -1.0 : 1.0;
      normals[vertex_of[i]] += sign * soup.normals[i];
    }
  }
  // Step 4: a vertex where separate fans of faces meet (the teapot's handle
  // touches its body at one control point) becomes one vertex per fan. Each
  // corner (a face at one of its vertices) joins the corners of the same
  // vertex across every manifold edge; the classes are the fans. (Reversing
  // faces above kept every edge's key, so `uses` still holds.)
  {
    std::vector<int> first_corner(faces.size() + 1, 0);
    for (std::size_t f = 0; f < faces.size(); ++f) {
      first_corner[f + 1] = first_corner[f] + static_cast<int>(faces[f].size());
    }
    std::vector<int> parent(first_corner.back());
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&parent](int x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    auto corner = [&](int f, int v) {
      const auto face = faces[f];
      return first_corner[f] +
             static_cast<int>(std::find(face.begin(), face.end(), v) - face.begin());
    };
    for_each_manifold_edge([&](const EdgeUse& e1, const EdgeUse& e2) {
      const int a = static_cast<int>(e1.key >> 32), b = static_cast<int>(e1.key & 0xffffffffu);
      for (int v : {a, b}) parent[find(corner(e1.face, v))] = find(corner(e2.face, v));
    });
    std::vector<int> fan_of_vertex(points.size(), -1);  // the first fan's root keeps the vertex
    std::unordered_map<int, int> copy_of_fan;
    for (std::size_t f = 0; f < faces.size(); ++f) {
      for (std::size_t i = 0; i < faces[f].size(); ++i) {
        int& v = faces[f][i];
        const int root = find(first_corner[f] + static_cast<int>(i));
        if (fan_of_vertex[v] < 0) fan_of_vertex[v] = root;
        if (fan_of_vertex[v] == root) continue;
        auto [it, inserted] = copy_of_fan.emplace(root, static_cast<int>(points.size()));
        if (inserted) {
          points.push_back(points[v]);
          normals.push_back(normals[v]);
          ++r.split_vertices;
        }
        v = it->second;
      }
    }
  }
  Polyhedron mesh;
  mesh.request_vertex_normals();
  mesh.request_face_normals();
  mesh.reserve(points.size(), faces.corners() / 2 + faces.corners() / 8, faces.size());
  std::vector<char> used(points.size(), 0);
  for (const auto& face : faces) {
    for (int v : face) used[v] = 1;
  }
  std::vector<Polyhedron::VertexHandle> handles(points.size());
  for (std::size_t v = 0; v < points.size(); ++v) {
    if (!used[v]) continue;  // only faces that were dropped used it
    handles[v] = mesh.add_vertex(to_openmesh(points[v]));
    const double length = glm::length(normals[v]);
    if (length > 0.0) mesh.set_normal(handles[v], to_openmesh(normals[v] / length));
  }
  // Step 5.
  const bool errors_were_enabled = omerr().is_enabled();
  omerr().disable();  // add_face reports refused faces on stderr; they are handled here
  std::vector<Polyhedron::VertexHandle> fh;
  for (const auto& face : faces) {
    fh.clear();
    for (int v : face) fh.push_back(handles[v]);
    if (mesh.add_face(fh).is_valid()) continue;
    ++r.split_faces;
    for (std::size_t i = 0; i < face.size(); ++i) {
      fh[i] = mesh.add_vertex(to_openmesh(points[face[i]]));
      const double length = glm::length(normals[face[i]]);
      if (length > 0.0) mesh.set_normal(fh[i], to_openmesh(normals[face[i]] / length));
    }
    mesh.add_face(fh);
  }
  if (errors_were_enabled) omerr().enable();
  mesh.update_face_normals();
  if (soup.normals.empty()) mesh.update_vertex_normals();
  return mesh;
}

}  // namespace sightline::meshing
