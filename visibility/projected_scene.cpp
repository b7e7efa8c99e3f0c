#include "visibility/projected_scene.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include "meshing/mesh_stats.h"
#include "meshing/triangulate_polygon.h"
#include "visibility/clip.h"
#include "visibility/intersecting_faces.h"
#include "visibility/predicates.h"

namespace sightline::visibility {

namespace {

using meshing::Polyhedron;

// Tags of a triangle edge before the coverage edges are known (a halfedge
// index for a polygon edge): on the near plane; a diagonal whose neighbour is
// absent or lies on the same side; a diagonal shared with a neighbour that
// continues on the other side.
constexpr int kCut = -1;
constexpr int kDiagonalOpen = -2;
constexpr int kDiagonalShared = -3;

glm::dvec2 xy(const glm::dvec3& p) {
  return {p.x, p.y};
}

// A float no greater than z, as a conservative grid key.
float nearest_float_below(double z) {
  const float f = static_cast<float>(z);
  return static_cast<double>(f) <= z ? f
                                     : std::nextafter(f, -std::numeric_limits<float>::infinity());
}

// Per face: whether its component is closed (no boundary edge) and lies
// wholly beyond the near plane; empty when no face's is. With the components
// known, those with a boundary edge are ruled out first (whatever the eye),
// and only the faces of the others are tested against the near plane.
// Otherwise the faces that spoil their component are found first, and the
// components are made only when some face does and some do not (a closed
// scene before the eye needs none, an open one none either when every face
// spoils). All in parallel.
std::vector<char> cullable_faces(const Polyhedron& mesh, const FaceTable& faces,
                                 std::span<const glm::dvec3> view_points, double near,
                                 const SceneOptions& options) {
  const std::size_t n = mesh.n_faces();
  auto for_faces = [&](auto&& visit) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096), [&](const auto& r) {
      for (std::size_t i = r.begin(); i < r.end(); ++i) visit(i);
    });
  };
  auto before_near = [&](std::size_t i) {
    auto cut = [&](int v) { return -view_points[v].z < near; };
    const std::array<int, 3>& c = faces.triangle[i];
    if (c[0] >= 0) return cut(c[0]) || cut(c[1]) || cut(c[2]);
    for (auto v : mesh.fv_range(mesh.face_handle(int(i))))
      if (cut(v.idx())) return true;
    return false;
  };
  int count = options.component_count;
  std::vector<int> made;
  const std::vector<int>* component = options.face_components;
  std::vector<char> ok;  // per component: not spoiled
  auto spoil = [&](std::size_t i) {
    std::atomic_ref<char>(ok[(*component)[i]]).store(0, std::memory_order_relaxed);
  };
  if (component) {
    ok.assign(std::size_t(count), 1);
    for_faces([&](std::size_t i) {
      if (faces.on_boundary[i]) spoil(i);
    });
    for_faces([&](std::size_t i) {
      if (std::atomic_ref<char>(ok[(*component)[i]]).load(std::memory_order_relaxed) &&
          before_near(i))
        spoil(i);
    });
  } else {
    std::vector<char> spoils(n, 0);
    const std::size_t spoiling = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, n, 4096), std::size_t{0},
        [&](const auto& r, std::size_t sum) {
          for (std::size_t i = r.begin(); i < r.end(); ++i) {
            spoils[i] = faces.on_boundary[i] != 0 || before_near(i);
            sum += spoils[i];
          }
          return sum;
        },
        std::plus<>());
    if (spoiling == 0) return std::vector<char>(n, 1);
    if (spoiling == n) return {};
    made = meshing::face_components(mesh, &count);
    component = &made;
    ok.assign(std::size_t(count), 1);
    for_faces([&](std::size_t i) {
      if (spoils[i]) spoil(i);
    });
  }
  if (std::none_of(ok.begin(), ok.end(), [](char c) { return c != 0; })) return {};
  std::vector<char> out(n);
  for_faces([&](std::size_t i) { out[i] = ok[(*component)[i]]; });
  return out;
}

void set_plane(ProjectedTriangle& t) {
  t.plane = depth_plane(t.p[0], t.p[1], t.p[2]);
}

}  // namespace

bool covers(const ProjectedTriangle& t, const glm::dvec2& q) {
  return orient2d(xy(t.p[0]), xy(t.p[1]), q) >= 0 && orient2d(xy(t.p[1]), xy(t.p[2]), q) >= 0 &&
         orient2d(xy(t.p[2]), xy(t.p[0]), q) >= 0;
}

glm::dvec3 depth_plane(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2) {
  const glm::dvec3 n = glm::cross(p1 - p0, p2 - p0);  // n.z > 0 for a positive area
  const double a = -n.x / n.z, b = -n.y / n.z;
  return {a, b, p0.z - a * p0.x - b * p0.y};
}

void depths_from_planes(const ProjectedScene& scene, VisibilityBuffer& buffer) {
  for (int y = 0; y < buffer.height; ++y)
    for (int x = 0; x < buffer.width; ++x) {
      const std::size_t i = buffer.index(x, y);
      if (buffer.triangle[i] >= 0)
        buffer.depth[i] = scene.triangles[buffer.triangle[i]].depth_at({x + 0.5, y + 0.5});
    }
}

core::BigVector<std::array<glm::dvec3, 3>> world_triangles(const ProjectedScene& scene) {
  core::BigVector<std::array<glm::dvec3, 3>> out(scene.triangles.size());
  for (std::size_t k = 0; k < out.size(); ++k)
    for (int i = 0; i < 3; ++i)
      out[k][i] = scene.view.to_world(scene.view.from_image(scene.triangles[k].p[i]));
  return out;
}

ProjectedScene project_scene(const Polyhedron& mesh, const View& view,
                             const SceneOptions& options) {
  ProjectedScene scene;
  scene.view = view;
  // First, while nothing else is held: the faces that interpenetrate.
  if (options.line_queries) scene.touching = intersecting_faces(mesh);
  const std::vector<char>& pierceable = scene.touching;
  scene.faces = options.faces ? options.faces : std::make_shared<const FaceTable>(face_table(mesh));
  const FaceTable& faces = *scene.faces;
  scene.facing = face_facing(faces, view);
  const bool lean = !options.line_queries;
  // Each vertex in view coordinates, and without line queries its image
  // where it lies beyond the near plane: a triangle wholly beyond it then
  // needs no triangulation, clipping or edge tags, as its corners' images
  // are what the general path below would make of it.
  core::BigBuffer<glm::dvec3> view_points(mesh.n_vertices());              // filled below
  core::BigBuffer<glm::dvec3> vertex_image(lean ? mesh.n_vertices() : 0);  // where used
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, mesh.n_vertices(), 4096), [&](const auto& r) {
        for (std::size_t v = r.begin(); v < r.end(); ++v) {
          view_points[v] = view.to_view(meshing::to_glm(mesh.point(mesh.vertex_handle(int(v)))));
          if (lean && -view_points[v].z >= view.near)
            vertex_image[v] = view.to_image(view_points[v]);
        }
      });
  std::vector<char> cullable;
  if (options.cull_back_faces)
    cullable = cullable_faces(mesh, faces, view_points, view.near, options);

  // Pass 1: triangulate every face (ear clipping where it is concave), clip
  // each triangle at the near plane and fan what is left; remember which side
  // of each polygon edge its triangle lies on (orient2d of the edge and the
  // triangle's third point).
  core::BigVector<int> side(lean ? 0 : mesh.n_halfedges(), 0);
  core::BigVector<std::array<int, 3>> tags;
  std::vector<glm::dvec3> world, polygon, image;
  std::vector<int> loop;  // the halfedge of polygon edge k (vertex k to k + 1)
  std::vector<int> ids;   // the mesh vertex of polygon vertex k
  scene.face_triangles.assign(mesh.n_faces() + 1, 0);
  core::BigVector<std::pair<int, int>> corner_faces;  // (vertex, face) of faces with triangles
  if (!lean) corner_faces.reserve(mesh.n_halfedges() / 2);
  std::vector<std::array<int, 3>> pieces;
  std::vector<ClippedVertex> clipped;
  struct Diagonal {
    int lo, hi;            // the polygon vertices it joins
    std::size_t triangle;  // in scene.triangles
    int edge, orientation;
  };
  std::vector<Diagonal> diagonals;
  auto culled = [&](Polyhedron::FaceHandle f) {
    return !cullable.empty() && cullable[f.idx()] && scene.facing[f.idx()] == Facing::back;
  };
  // A triangle wholly beyond the near plane, into t: its corners as given,
  // turned counter-clockwise in the image (its plane is set later). Fast::no for
  // any other face; Fast::edge_on when it has no area in the image (it hides
  // nothing and makes no triangle).
  enum class Fast { no, edge_on, yes };
  auto fast_triangle = [&](Polyhedron::FaceHandle f, ProjectedTriangle& t) {
    if (!lean) return Fast::no;
    const std::array<int, 3>& c = faces.triangle[f.idx()];
    if (c[0] < 0) return Fast::no;  // not a triangle
    if (-view_points[c[0]].z < view.near || -view_points[c[1]].z < view.near ||
        -view_points[c[2]].z < view.near)
      return Fast::no;
    t.p = {vertex_image[c[0]], vertex_image[c[1]], vertex_image[c[2]]};
    t.vertex = c;
    t.face = f.idx();
    t.coverage_edges = 0;
    const int o = orient2d(xy(t.p[0]), xy(t.p[1]), xy(t.p[2]));
    if (o == 0) return Fast::edge_on;
    if (o < 0) {
      std::swap(t.p[1], t.p[2]);
      std::swap(t.vertex[1], t.vertex[2]);
    }
    return Fast::yes;
  };
  // When every face is culled or such a triangle (a triangle mesh before the
  // near plane, the common case of a large scene), the faces are projected
  // in parallel, each into the place of its own index: each makes one
  // triangle or none. Only when some make none are the triangles then
  // gathered into their places by a prefix sum. A face that needs the
  // general path stops the projection, which then starts again below.
  struct Count {
    bool fast = true;  // every face so far culled or a triangle beyond the near plane
    int culled = 0;
    std::size_t made = 0;
  };
  std::atomic<bool> slow{!lean};
  if (lean) scene.triangles.resize(mesh.n_faces());
  const Count count =
      !lean ? Count{false, 0, 0}
            : tbb::parallel_reduce(
                  tbb::blocked_range<std::size_t>(0, mesh.n_faces(), 4096), Count{},
                  [&](const tbb::blocked_range<std::size_t>& r, Count c) {
                    c.fast = c.fast && !slow.load(std::memory_order_relaxed);
                    for (std::size_t i = r.begin(); c.fast && i < r.end(); ++i) {
                      const auto f = mesh.face_handle(int(i));
                      ProjectedTriangle& t = scene.triangles[i];
                      const bool out = culled(f);
                      const Fast kind = out ? Fast::no : fast_triangle(f, t);
                      c.fast = out || kind != Fast::no;
                      c.culled += out;
                      c.made += kind == Fast::yes;
                      scene.face_triangles[i + 1] = kind == Fast::yes;
                      if (kind == Fast::yes) set_plane(t);
                    }
                    if (!c.fast) slow.store(true, std::memory_order_relaxed);
                    return c;
                  },
                  [](Count x, const Count& y) {
                    return Count{x.fast && y.fast, x.culled + y.culled, x.made + y.made};
                  });
  if (count.fast) {
    scene.culled_faces = count.culled;
    for (std::size_t f = 1; f <= mesh.n_faces(); ++f)
      scene.face_triangles[f] += scene.face_triangles[f - 1];
    if (count.made < mesh.n_faces()) {
      core::BigBuffer<ProjectedTriangle> gathered(count.made);
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, mesh.n_faces(), 4096),
                        [&](const auto& r) {
                          for (std::size_t i = r.begin(); i < r.end(); ++i)
                            if (scene.face_triangles[i + 1] > scene.face_triangles[i])
                              gathered[scene.face_triangles[i]] = scene.triangles[i];
                        });
      scene.triangles.swap(gathered);
    }
    return scene;
  }
  scene.triangles.clear();
  // A triangle cut by the near plane becomes at most two.
  const std::size_t most_triangles = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, mesh.n_faces(), 4096), std::size_t{0},
      [&](const tbb::blocked_range<std::size_t>& r, std::size_t sum) {
        for (std::size_t i = r.begin(); i < r.end(); ++i) {
          const auto f = mesh.face_handle(int(i));
          bool near_cut = false;
          std::size_t valence = 0;
          for (auto w : mesh.fv_range(f)) {
            near_cut = near_cut || -view_points[w.idx()].z < view.near;
            ++valence;
          }
          sum += (near_cut ? 2 : 1) * (valence - 2);
        }
        return sum;
      },
      std::plus<>());
  scene.triangles.reserve(most_triangles);
  if (!lean) tags.reserve(most_triangles);
  std::fill(scene.face_triangles.begin(), scene.face_triangles.end(), 0);
  for (auto f : mesh.faces()) {
    if (culled(f)) {
      ++scene.culled_faces;
      continue;
    }
    ProjectedTriangle fast;
    if (const Fast kind = fast_triangle(f, fast); kind != Fast::no) {
      if (kind == Fast::yes) scene.triangles.push_back(fast);
      scene.face_triangles[f.idx() + 1] = static_cast<std::uint32_t>(scene.triangles.size());
      continue;
    }
    world.clear();
    polygon.clear();
    loop.clear();
    ids.clear();
    // From the face's first vertex as given (OpenMesh keeps the halfedge into it).
    const auto first = mesh.next_halfedge_handle(mesh.halfedge_handle(f));
    auto h = first;
    do {
      const auto v = mesh.from_vertex_handle(h);
      world.push_back(meshing::to_glm(mesh.point(v)));
      polygon.push_back(view_points[v.idx()]);
      ids.push_back(v.idx());
      loop.push_back(h.idx());
      h = mesh.next_halfedge_handle(h);
    } while (h != first);
    const int n = static_cast<int>(polygon.size());
    meshing::triangulate_polygon(world, pieces);
    diagonals.clear();
    bool cut = false;
    for (const auto& corner : pieces) {
      const std::array<glm::dvec3, 3> triangle = {polygon[corner[0]], polygon[corner[1]],
                                                  polygon[corner[2]]};
      clip_polygon_near(triangle, view.near, clipped);
      cut = cut || clipped.size() != 3 ||
            std::any_of(clipped.begin(), clipped.end(),
                        [](const ClippedVertex& v) { return v.edge < 0; });
      const int m = static_cast<int>(clipped.size());
      if (m < 3) continue;
      image.resize(m);
      for (int i = 0; i < m; ++i) image[i] = view.to_image(clipped[i].point);
      auto vertex_of = [&](int i) {
        return clipped[i].corner < 0 ? -1 : ids[corner[clipped[i].corner]];
      };
      // The tag of the clipped edge starting at vertex i: a polygon edge's
      // halfedge, a diagonal of the triangulation, or the near-plane cut.
      auto edge_tag = [&](int i, int* diagonal) {
        *diagonal = -1;
        const int e = clipped[i].edge;
        if (e < 0) return kCut;
        const int a = corner[e], b = corner[(e + 1) % 3];
        if (b == (a + 1) % n) return loop[a];
        *diagonal = e;
        return kDiagonalOpen;
      };
      int previous_orientation = 0;  // of the fan triangle before, across the diagonal 0-s
      int previous_diagonal = 2;     // where that diagonal sits in its (possibly swapped) tags
      for (int s = 1; s + 1 < m; ++s) {
        ProjectedTriangle t;
        t.p = {image[0], image[s], image[s + 1]};
        t.vertex = {vertex_of(0), vertex_of(s), vertex_of(s + 1)};
        t.face = f.idx();
        const int o = orient2d(xy(t.p[0]), xy(t.p[1]), xy(t.p[2]));
        std::array<int, 3> diagonal = {-1, -1, -1};
        std::array<int, 3> tag = {s == 1 ? edge_tag(0, &diagonal[0]) : kDiagonalOpen,
                                  edge_tag(s, &diagonal[1]),
                                  s + 2 == m ? edge_tag(m - 1, &diagonal[2]) : kDiagonalOpen};
        // The fan diagonal 0-s inside the clipped triangle is shared with the
        // previous fan triangle; it bounds the coverage unless that triangle
        // continues on the other side.
        if (s > 1 && o != 0 && o == previous_orientation) {
          tag[0] = kDiagonalShared;
          if (!lean) tags.back()[previous_diagonal] = kDiagonalShared;  // its edge s -> 0 likewise
        }
        previous_orientation = o;
        previous_diagonal = o < 0 ? 0 : 2;
        if (o == 0) continue;  // zero projected area: edge-on, hides nothing
        for (int k = 0; k < 3; ++k)
          if (!lean && tag[k] >= 0) side[tag[k]] = o;
        if (o < 0) {
          std::swap(t.p[1], t.p[2]);
          std::swap(t.vertex[1], t.vertex[2]);
          tag = {tag[2], tag[1], tag[0]};
          diagonal = {diagonal[2], diagonal[1], diagonal[0]};
        }
        for (int k = 0; k < 3; ++k) {
          if (diagonal[k] < 0) continue;
          const int a = corner[diagonal[k]], b = corner[(diagonal[k] + 1) % 3];
          diagonals.push_back({std::min(a, b), std::max(a, b), scene.triangles.size(), k, o});
        }
        scene.triangles.push_back(t);
        if (!lean) tags.push_back(tag);
      }
    }
    // A diagonal of the triangulation is shared by the two triangles on its
    // sides when both are there and continue on opposite sides in the image.
    std::sort(diagonals.begin(), diagonals.end(), [](const Diagonal& x, const Diagonal& y) {
      return std::pair(x.lo, x.hi) < std::pair(y.lo, y.hi);
    });
    for (std::size_t i = 0; i + 1 < (lean ? 0 : diagonals.size()); ++i) {
      const Diagonal &x = diagonals[i], &y = diagonals[i + 1];
      if (x.lo != y.lo || x.hi != y.hi) continue;
      if (x.orientation == y.orientation) {
        tags[x.triangle][x.edge] = kDiagonalShared;
        tags[y.triangle][y.edge] = kDiagonalShared;
      }
      ++i;
    }
    if (cut) ++scene.clipped_faces;
    if (!lean && scene.triangles.size() > scene.face_triangles[f.idx()])
      for (int v : ids) corner_faces.push_back({v, f.idx()});
    scene.face_triangles[f.idx() + 1] = static_cast<std::uint32_t>(scene.triangles.size());
  }
  // Faces skipped (culled) before the loop body left their end unset.
  for (std::size_t f = 1; f <= mesh.n_faces(); ++f)
    scene.face_triangles[f] = std::max(scene.face_triangles[f], scene.face_triangles[f - 1]);
  // Pass 2: the coverage edges, now that both sides of every polygon edge are known.
  core::BigVector<std::int32_t> halfedge_code(lean ? 0 : mesh.n_halfedges(), -1);
  tbb::parallel_for(std::size_t{0}, lean ? scene.triangles.size() : 0,
                    [&](std::size_t k) { set_plane(scene.triangles[k]); });
  for (std::size_t k = 0; k < (lean ? 0 : scene.triangles.size()); ++k) {
    ProjectedTriangle& t = scene.triangles[k];
    std::uint8_t bits = 0;
    for (int e = 0; e < 3; ++e) {
      const int tag = tags[k][e];
      bool bounds = true;
      if (tag == kDiagonalShared) {
        bounds = false;
      } else if (tag >= 0) {
        const auto h = mesh.halfedge_handle(tag);
        const auto o = mesh.opposite_halfedge_handle(h);
        bounds = mesh.is_boundary(o) || side[o.idx()] != side[tag];
        halfedge_code[tag] = static_cast<std::int32_t>(4 * k + e);
      }
      if (bounds) bits |= std::uint8_t(1u << e);
    }
    t.coverage_edges = bits;
    set_plane(t);
  }
  // Release what pass 1 needed before the grids are built.
  core::BigVector<int>().swap(side);
  core::BigVector<std::array<int, 3>>().swap(tags);
  if (!options.line_queries) return scene;
  core::BigVector<Box2> boxes(scene.triangles.size());
  core::BigVector<float> nearest(scene.triangles.size());
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    double z = 1e300;
    for (const auto& p : scene.triangles[k].p) {
      boxes[k].add(xy(p));
      z = std::min(z, p.z);
    }
    nearest[k] = nearest_float_below(z);
  }
  scene.grid = ImageGrid(boxes, scene.triangles.size(), nearest);

  // The coverage edges and their grid.
  for (std::size_t k = 0; k < scene.triangles.size(); ++k) {
    const ProjectedTriangle& t = scene.triangles[k];
    for (int e = 0; e < 3; ++e)
      if (t.coverage_edges & (1u << e))
        scene.coverage_edges.push_back({static_cast<std::uint32_t>(4 * k + e)});
  }
  boxes.resize(scene.coverage_edges.size());
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    boxes[k] = Box2{};
    const CoverageEdge& c = scene.coverage_edges[k];
    const ProjectedTriangle& t = scene.triangles[c.triangle()];
    boxes[k].add(xy(t.p[c.edge()]));
    boxes[k].add(xy(t.p[(c.edge() + 1) % 3]));
  }
  nearest.resize(scene.coverage_edges.size());
  for (std::size_t k = 0; k < nearest.size(); ++k) {
    const auto& t = scene.triangles[scene.coverage_edges[k].triangle()];
    nearest[k] = nearest_float_below(std::min({t.p[0].z, t.p[1].z, t.p[2].z}));
  }
  scene.coverage_grid = ImageGrid(boxes, scene.coverage_edges.size(), nearest);

  // Across each polygon edge of each face.
  scene.face_start.assign(mesh.n_faces() + 1, 0);
  scene.across.reserve(mesh.n_halfedges());
  for (auto f : mesh.faces()) {
    for (auto h : mesh.fh_range(f))
      scene.across.push_back(h.opp().is_boundary() ? -1 : halfedge_code[h.opp().idx()]);
    scene.face_start[f.idx() + 1] = static_cast<std::uint32_t>(scene.across.size());
  }
  core::BigVector<std::int32_t>().swap(halfedge_code);

  // The faces around each vertex (only faces with triangles can hide), by a
  // counting sort of the (vertex, face) pairs pass 1 gathered.
  scene.vertex_start.assign(mesh.n_vertices() + 1, 0);
  for (const auto& [v, f] : corner_faces) ++scene.vertex_start[v + 1];
  for (std::size_t v = 0; v < mesh.n_vertices(); ++v)
    scene.vertex_start[v + 1] += scene.vertex_start[v];
  scene.faces_around.resize(scene.vertex_start.back());
  {
    core::BigVector<std::uint32_t> fill(scene.vertex_start.begin(), scene.vertex_start.end() - 1);
    for (const auto& [v, f] : corner_faces) scene.faces_around[fill[v]++] = f;
  }
  core::BigVector<std::pair<int, int>>().swap(corner_faces);

  // The triangles that pass through others, and their grid.
  for (std::size_t k = 0; k < scene.triangles.size(); ++k)
    if (pierceable[scene.triangles[k].face])
      scene.intersecting.push_back(static_cast<std::uint32_t>(k));
  boxes.resize(scene.intersecting.size());
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    boxes[k] = Box2{};
    for (const auto& p : scene.triangles[scene.intersecting[k]].p) boxes[k].add(xy(p));
  }
  scene.intersecting_grid = ImageGrid(boxes, scene.intersecting.size());
  return scene;
}

}  // namespace sightline::visibility
