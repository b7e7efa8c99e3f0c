// Interpenetrating faces.
//  1. Triangulate each face (as projected scenes do) and box it in world
//     coordinates.
//  2. File the boxes in a uniform grid over the two longest axes of the
//     mesh's box (a surface stacks only a few layers along the third).
//  3. For each face, the faces in its cells with a larger index whose 3D
//     boxes overlap and which share no vertex with it are candidates; a
//     triangle pair is rejected when its shadows on the grid's plane are
//     clearly apart or one lies strictly on one side of the other's plane,
//     and decided exactly otherwise.
#include "visibility/intersecting_faces.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <tuple>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "meshing/triangulate_polygon.h"
#include "visibility/image_grid.h"
#include "visibility/predicates.h"

namespace sightline::visibility {

namespace {

using Triangle = std::array<glm::dvec3, 3>;

struct Box3 {
  glm::dvec3 lo{1e300}, hi{-1e300};
  void add(const glm::dvec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  bool overlaps(const Box3& o) const {
    return lo.x <= o.hi.x && o.lo.x <= hi.x && lo.y <= o.hi.y && o.lo.y <= hi.y && lo.z <= o.hi.z &&
           o.lo.z <= hi.z;
  }
};

// Whether every vertex of b lies strictly on one side of a's plane. False
// when the products overflow (coordinates near the largest double): the
// screens reject only what they can compute.
bool one_side(const Triangle& a, const Triangle& b) {
  const glm::dvec3 n = glm::cross(a[1] - a[0], a[2] - a[0]);
  double lo = 1e300, hi = -1e300, scale = 0.0;
  for (const auto& q : b) {
    const double d = glm::dot(n, q - a[0]);
    if (!std::isfinite(d)) return false;
    lo = std::min(lo, d);
    hi = std::max(hi, d);
    scale = std::max(scale, std::abs(d));
  }
  const double tol = 1e-12 * scale;
  return lo > tol || hi < -tol;
}

// Whether the shadows of the two triangles on the plane of axes u, v are
// clearly apart (a separating line along one of their edges, with a margin
// against rounding): then the triangles cannot meet in space. Edges whose
// products overflow separate nothing.
bool apart_in_plane(const Triangle& a, const Triangle& b, int u, int v) {
  auto test = [&](const Triangle& s, const Triangle& t) {
    for (int e = 0; e < 3; ++e) {
      const glm::dvec2 p(s[e][u], s[e][v]), q(s[(e + 1) % 3][u], s[(e + 1) % 3][v]);
      const glm::dvec2 r(s[(e + 2) % 3][u], s[(e + 2) % 3][v]);
      const glm::dvec2 n(p.y - q.y, q.x - p.x);
      const double side = glm::dot(n, r - p);
      double lo = 1e300, scale = std::abs(side);
      bool finite = std::isfinite(side);
      for (const auto& w : t) {
        const double d = glm::dot(n, glm::dvec2(w[u], w[v]) - p) * (side < 0 ? -1.0 : 1.0);
        finite = finite && std::isfinite(d);
        lo = std::min(lo, -d);
        scale = std::max(scale, std::abs(d));
      }
      if (finite && lo > 1e-9 * scale) return true;  // every vertex of t beyond the edge
    }
    return false;
  };
  return test(a, b) || test(b, a);
}

// Steps 1-3: calls found(i, j) (from any thread) for each pair i < j of
// faces that share a point and no vertex, unless wanted(i, j) says the pair
// need not be decided.
template <class Wanted, class Found>
void for_each_crossing_pair(const meshing::Polyhedron& mesh, Wanted wanted, Found found) {
  const std::size_t n = mesh.n_faces();
  if (n < 2) return;
  // 2. The plane of the two longest axes of the mesh's box.
  Box3 all;
  for (auto v : mesh.vertices()) all.add(meshing::to_glm(mesh.point(v)));
  const glm::dvec3 extent = all.hi - all.lo;
  int drop = 0;  // the shortest axis
  for (int axis = 1; axis < 3; ++axis)
    if (extent[axis] < extent[drop]) drop = axis;
  const int u = drop == 0 ? 1 : 0, v = drop == 2 ? 1 : 2;
  // 1. Triangles (as corner indices) and boxes: in the plane, and along the
  // dropped axis.
  struct Piece {
    std::uint32_t a, b, c;  // positions in `corners`
  };
  core::BigVector<std::uint32_t> first(n + 1, 0), corner_start(n + 1, 0);
  core::BigVector<Piece> pieces;
  core::BigVector<int> corners;  // the vertices of each face
  pieces.reserve(mesh.n_halfedges() / 2);
  corners.reserve(mesh.n_halfedges() / 2 + n);
  core::BigVector<Box2> flat(n);
  core::BigVector<glm::dvec2> along(n, glm::dvec2(1e300, -1e300));  // range on the dropped axis
  std::vector<glm::dvec3> polygon;
  std::vector<std::array<int, 3>> fan;
  for (auto f : mesh.faces()) {
    const std::size_t i = static_cast<std::size_t>(f.idx());
    const auto base = static_cast<std::uint32_t>(corners.size());
    polygon.clear();
    for (auto w : mesh.fv_range(f)) {  // from the face's first vertex, as projected scenes do
      corners.push_back(w.idx());
      const glm::dvec3 p = meshing::to_glm(mesh.point(w));
      polygon.push_back(p);
      flat[i].add({p[u], p[v]});
      along[i] = {std::min(along[i].x, p[drop]), std::max(along[i].y, p[drop])};
    }
    meshing::triangulate_polygon(polygon, fan);
    for (const auto& c : fan) pieces.push_back({base + c[0], base + c[1], base + c[2]});
    first[i + 1] = static_cast<std::uint32_t>(pieces.size());
    corner_start[i + 1] = static_cast<std::uint32_t>(corners.size());
  }
  auto triangle = [&](const Piece& p) {
    auto at = [&](std::uint32_t k) {
      return meshing::to_glm(mesh.point(meshing::Polyhedron::VertexHandle(corners[k])));
    };
    return Triangle{at(p.a), at(p.b), at(p.c)};
  };
  // Cells about the size of a median face, so that a face meets a few cells
  // and a cell a few faces, whatever the faces' sizes.
  std::vector<double> areas(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double a = (flat[i].hi.x - flat[i].lo.x) * (flat[i].hi.y - flat[i].lo.y);
    areas[i] = a > 0.0 ? a : 0.0;  // NaN (an overflowing width times 0): 0
  }
  std::nth_element(areas.begin(), areas.begin() + n / 2, areas.end());
  const double plane_area = std::max(extent[u], 1e-300) * std::max(extent[v], 1e-300);
  const double median = std::max(areas[n / 2], plane_area / (4.0 * double(n)));
  const double cells = plane_area / median;  // NaN when both overflow: one cell
  const ImageGrid grid(flat, cells >= 1.0
                                 ? static_cast<std::size_t>(std::min(cells, 2.0 * double(n)))
                                 : std::size_t(1));
  // 3. Candidates and exact decisions, in parallel over the faces; a pair is
  // visited from its smaller index.
  tbb::enumerable_thread_specific<std::vector<std::uint32_t>> stamps(
      [n] { return std::vector<std::uint32_t>(n, std::uint32_t(-1)); });
  tbb::parallel_for(
      tbb::blocked_range<std::uint32_t>(0, static_cast<std::uint32_t>(n), 4096),
      [&](const tbb::blocked_range<std::uint32_t>& range) {
        std::vector<std::uint32_t>& stamp = stamps.local();
        std::vector<std::uint32_t> near;
        for (std::uint32_t i = range.begin(); i != range.end(); ++i) {
          near.clear();
          grid.for_each_in_box(flat[i], [&](std::uint32_t j) {
            if (j <= i || stamp[j] == i) return;
            stamp[j] = i;
            if (flat[i].overlaps(flat[j]) && along[i].x <= along[j].y && along[j].x <= along[i].y)
              near.push_back(j);
          });
          for (std::uint32_t j : near) {
            if (!wanted(i, j)) continue;
            bool joined = false;
            for (std::uint32_t a = corner_start[i]; a < corner_start[i + 1] && !joined; ++a)
              for (std::uint32_t b = corner_start[j]; b < corner_start[j + 1]; ++b)
                if (corners[a] == corners[b]) {
                  joined = true;
                  break;
                }
            if (joined) continue;
            auto meet = [&] {
              for (std::uint32_t a = first[i]; a < first[i + 1]; ++a)
                for (std::uint32_t b = first[j]; b < first[j + 1]; ++b) {
                  const Triangle ta = triangle(pieces[a]), tb = triangle(pieces[b]);
                  if (apart_in_plane(ta, tb, u, v) || one_side(ta, tb) || one_side(tb, ta))
                    continue;
                  if (triangles_intersect(ta, tb)) return true;
                }
              return false;
            };
            if (meet()) found(i, j);
          }
        }
      });
}

}  // namespace

std::vector<FacePair> intersecting_face_pairs(const meshing::Polyhedron& mesh) {
  tbb::enumerable_thread_specific<std::vector<FacePair>> found;
  for_each_crossing_pair(
      mesh, [](std::uint32_t, std::uint32_t) { return true; },
      [&](std::uint32_t i, std::uint32_t j) {
        found.local().push_back({i, j});
      });
  std::vector<FacePair> pairs;
  for (const auto& local : found) pairs.insert(pairs.end(), local.begin(), local.end());
  std::sort(pairs.begin(), pairs.end(), [](const FacePair& x, const FacePair& y) {
    return std::tie(x.a, x.b) < std::tie(y.a, y.b);
  });
  return pairs;
}

std::vector<char> intersecting_faces(const meshing::Polyhedron& mesh) {
  // A pair both of whose faces are known to touch something need not be decided.
  core::BigVector<std::atomic<char>> hit(mesh.n_faces());
  for_each_crossing_pair(
      mesh,
      [&](std::uint32_t i, std::uint32_t j) {
        return !(hit[i].load(std::memory_order_relaxed) && hit[j].load(std::memory_order_relaxed));
      },
      [&](std::uint32_t i, std::uint32_t j) {
        hit[i].store(1, std::memory_order_relaxed);
        hit[j].store(1, std::memory_order_relaxed);
      });
  std::vector<char> out(mesh.n_faces());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = hit[i].load();
  return out;
}

}  // namespace sightline::visibility
