// Every hidden-surface solver renders the same image: on each test scene, the
// face seen at every pixel is the z-buffer's, except at ties (a pixel centre
// within rounding of an edge of one of the two triangles, or where the two
// faces' depths agree), which are counted and bounded.
#include <cctype>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "meshing/mesh_stats.h"
#include "tests/support/render_scenes.h"
#include "visibility/bsp_tree.h"
#include "visibility/bvh.h"
#include "visibility/predicates.h"
#include "visibility/ray_casting.h"
#include "visibility/scan_convert.h"
#include "visibility/solvers.h"
#include "visibility/z_buffer.h"

namespace sightline::visibility {
namespace {

using test::RenderScene;

// The distance in pixels from q to the nearest edge of the triangle's projection.
double edge_distance(const ProjectedTriangle& t, const glm::dvec2& q) {
  double d = 1e300;
  for (int i = 0; i < 3; ++i) {
    const glm::dvec2 a(t.p[i]), b(t.p[(i + 1) % 3]);
    const glm::dvec2 ab = b - a;
    const double s = std::clamp(glm::dot(q - a, ab) / std::max(glm::dot(ab, ab), 1e-300), 0.0, 1.0);
    d = std::min(d, glm::length(a + s * ab - q));
  }
  return d;
}

struct Comparison {
  int covered = 0;     // pixels the reference covers
  int ties = 0;        // pixels that differ where a pixel centre lies on an edge
  int depth_ties = 0;  // pixels that differ where both faces are at one depth (coplanar)
  int wrong = 0;       // pixels that differ otherwise
  std::string first_wrong;
};

// Compares `got` with the reference buffer of the same scene.
Comparison compare(const ProjectedScene& scene, const VisibilityBuffer& want,
                   const VisibilityBuffer& got) {
  Comparison c;
  for (int y = 0; y < want.height; ++y)
    for (int x = 0; x < want.width; ++x) {
      const std::size_t i = want.index(x, y);
      const int a = want.triangle[i], b = got.triangle[i];
      c.covered += a >= 0;
      const int fa = a < 0 ? -1 : scene.triangles[a].face,
                fb = b < 0 ? -1 : scene.triangles[b].face;
      if (fa == fb) continue;
      const glm::dvec2 q(x + 0.5, y + 0.5);
      const bool tie = (a >= 0 && edge_distance(scene.triangles[a], q) < 1e-6) ||
                       (b >= 0 && edge_distance(scene.triangles[b], q) < 1e-6);
      bool depth_tie = false;
      if (a >= 0 && b >= 0) {
        const double za = scene.triangles[a].depth_at(q), zb = scene.triangles[b].depth_at(q);
        depth_tie = std::abs(za - zb) <= 1e-9 * (std::abs(za) + std::abs(zb));
      }
      if (tie) {
        ++c.ties;
      } else if (depth_tie) {
        ++c.depth_ties;
      } else if (++c.wrong == 1) {
        c.first_wrong = "pixel (" + std::to_string(x) + ", " + std::to_string(y) + "): face " +
                        std::to_string(fa) + " expected, " + std::to_string(fb) + " found";
      }
    }
  return c;
}

}  // namespace

// Test names show the solver's name.
void PrintTo(const HiddenSurfaceSolver& solver, std::ostream* os) {
  *os << solver.name;
}

namespace {

class EverySolver : public testing::TestWithParam<std::tuple<HiddenSurfaceSolver, int>> {};

TEST_P(EverySolver, NamesTheZBuffersFaceAtEveryPixelButTies) {
  const auto& [solver, scene_index] = GetParam();
  const RenderScene s = test::render_scenes()[scene_index];
  SCOPED_TRACE(s.name);
  SceneOptions options;
  options.line_queries = false;
  const ProjectedScene scene = project_scene(s.mesh, make_view(s.camera), options);
  SolverStats reference_stats, stats;
  const VisibilityBuffer want = solve_z_buffer(scene, reference_stats);
  const VisibilityBuffer got = solver.solve(scene, stats);
  EXPECT_EQ(stats.get("unresolved"), 0u) << "every cycle and penetration is split";
  ASSERT_EQ(got.width, want.width);
  ASSERT_EQ(got.height, want.height);
  const Comparison c = compare(scene, want, got);
  EXPECT_GT(c.covered, want.width * want.height / 20) << "the scene should fill the view";
  EXPECT_EQ(c.wrong, 0) << c.first_wrong;
  EXPECT_LE(c.ties, 2 + c.covered / 200) << "ties on shared edges should be rare";
  // Coplanar overlapping faces may go either way; elsewhere faces meet at a
  // depth only along their lines of intersection.
  if (s.name != "coplanar_squares") {
    EXPECT_LE(c.depth_ties, 2 + c.covered / 200);
  }
  // Where the faces agree, so do the depths.
  for (std::size_t i = 0; i < want.triangle.size(); ++i)
    if (want.triangle[i] >= 0 && want.triangle[i] == got.triangle[i]) {
      ASSERT_EQ(want.depth[i], got.depth[i]);
    }
}

std::string name_of(const testing::TestParamInfo<EverySolver::ParamType>& info) {
  std::string name = std::string(std::get<0>(info.param).name) + "_" +
                     test::render_scenes()[std::get<1>(info.param)].name;
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Scenes, EverySolver,
                         testing::Combine(testing::ValuesIn(hidden_surface_solvers().begin(),
                                                            hidden_surface_solvers().end()),
                                          testing::Range(0, int(test::render_scenes().size()))),
                         name_of);

// The mesh's faces fanned into world triangles, and the face of each.
std::vector<std::array<glm::dvec3, 3>> fan(const meshing::Polyhedron& mesh,
                                           std::vector<int>& face) {
  std::vector<std::array<glm::dvec3, 3>> out;
  face.clear();
  for (auto f : mesh.faces()) {
    std::vector<glm::dvec3> p;
    for (auto v : f.vertices()) p.push_back(meshing::to_glm(mesh.point(v)));
    for (std::size_t i = 1; i + 1 < p.size(); ++i) {
      out.push_back({p[0], p[i], p[i + 1]});
      face.push_back(f.idx());
    }
  }
  return out;
}

// The eyes around a scene from which the view-independent structures are drawn.
std::vector<Camera> cameras_around() {
  std::vector<Camera> cameras;
  for (const glm::dvec3& eye : {glm::dvec3(5, -7, 4), glm::dvec3(-6, 2, 3),
                                glm::dvec3(0.5, 0.7, -8), glm::dvec3(0.2, -0.3, 0.4)}) {
    Camera c = test::small_camera(eye, {0, 0, 0}, 60.0);
    cameras.push_back(c);
  }
  cameras[1].projection = Projection::orthographic;
  cameras[1].ortho_height = 5.0;
  return cameras;
}

// Per pixel, the mesh face a structure drawn from `view` shows, against the
// z-buffer's; counts the pixels that differ away from ties.
int wrong_faces(const meshing::Polyhedron& mesh, const View& view, const VisibilityBuffer& got,
                const std::vector<int>& face_of) {
  SceneOptions options;
  options.line_queries = false;
  const ProjectedScene scene = project_scene(mesh, view, options);
  SolverStats stats;
  const VisibilityBuffer want = solve_z_buffer(scene, stats);
  int wrong = 0;
  for (int y = 0; y < want.height; ++y)
    for (int x = 0; x < want.width; ++x) {
      const std::size_t i = want.index(x, y);
      const int a = want.triangle[i] < 0 ? -1 : scene.triangles[want.triangle[i]].face;
      const int b = got.triangle[i] < 0 ? -1 : face_of[got.triangle[i]];
      if (a == b) continue;
      const glm::dvec2 q(x + 0.5, y + 0.5);
      if (want.triangle[i] >= 0 && edge_distance(scene.triangles[want.triangle[i]], q) < 1e-6)
        continue;
      ++wrong;
    }
  return wrong;
}

// The solvers' lean projection (triangles beyond the near plane taken
// directly, in parallel when that is every face) makes the triangles the
// general path of the line queries makes, bit for bit, on every scene (the
// eye inside one of them cuts faces at the near plane, so that its lean
// projection goes the general way).
TEST(ProjectedScene, LeanProjectionEqualsTheGeneralOne) {
  int parallel = 0;  // scenes of triangles wholly beyond the near plane
  for (const RenderScene& s : test::render_scenes()) {
    SCOPED_TRACE(s.name);
    const View view = make_view(s.camera);
    SceneOptions lean;
    lean.line_queries = false;
    const ProjectedScene got = project_scene(s.mesh, view, lean);
    const ProjectedScene want = project_scene(s.mesh, view);
    bool triangles = true;
    for (auto f : s.mesh.faces()) triangles = triangles && s.mesh.valence(f) == 3;
    parallel += triangles && want.clipped_faces == 0;
    EXPECT_EQ(got.culled_faces, want.culled_faces);
    EXPECT_EQ(got.clipped_faces, want.clipped_faces);
    ASSERT_EQ(got.face_triangles.size(), want.face_triangles.size());
    EXPECT_TRUE(std::equal(got.face_triangles.begin(), got.face_triangles.end(),
                           want.face_triangles.begin()));
    ASSERT_EQ(got.triangles.size(), want.triangles.size());
    for (std::size_t k = 0; k < got.triangles.size(); ++k) {
      const ProjectedTriangle &g = got.triangles[k], &w = want.triangles[k];
      ASSERT_EQ(g.face, w.face) << k;
      ASSERT_EQ(g.vertex, w.vertex) << k;
      ASSERT_EQ(g.p, w.p) << k;
      ASSERT_EQ(g.plane, w.plane) << k;
    }
  }
  EXPECT_GT(parallel, 0) << "some scene takes the parallel path";
}

// Given a closed tetrahedron before the eye, a closed one around the eye (cut
// by the near plane) and an open ceiling before the eye, seen from behind,
// all triangles,
// Then culling by the components the world knows culls what culling by the
// components it finds culls, on both projections: the back faces of the
// first tetrahedron only, gathered out of the lean projection's places.
TEST(ProjectedScene, CullingByKnownComponentsEqualsCullingByFoundOnes) {
  meshing::Polyhedron mesh;
  test::add_tetrahedron(mesh, {{{2, 2, 0}, {3, 2, 0}, {2, 3, 0}, {2.3, 2.3, 1}}});
  test::add_tetrahedron(mesh, {{{-3, -3, -1}, {3, -3, -1}, {0, 3, -1}, {0, 0, 4}}});
  // The open surface: a ceiling before the eye, seen from below (from behind).
  test::add_polygon(mesh, {{1, 1, 2}, {6, 1, 2}, {6, 6, 2}});
  test::add_polygon(mesh, {{1, 1, 2}, {6, 6, 2}, {1, 6, 2}});
  Camera c;
  c.eye = {0.0, 0.0, 0.5};
  c.target = {2.5, 2.5, 0.3};
  c.up = {0.0, 0.0, 1.0};
  c.width = 64;
  c.height = 48;
  const View view = make_view(c);
  int count = 0;
  const std::vector<int> components = meshing::face_components(mesh, &count);
  ASSERT_EQ(count, 4);
  int back = 0;  // of the first tetrahedron
  const std::vector<Facing> facing = face_facing(mesh, view);
  for (int f = 0; f < 4; ++f) back += facing[f] == Facing::back;
  ASSERT_GT(back, 0);
  EXPECT_EQ(facing[8], Facing::back);
  EXPECT_EQ(facing[9], Facing::back);
  for (const bool lean : {false, true}) {
    SCOPED_TRACE(lean ? "lean" : "line queries");
    SceneOptions found;
    found.line_queries = !lean;
    SceneOptions known = found;
    known.face_components = &components;
    known.component_count = count;
    const ProjectedScene a = project_scene(mesh, view, found);
    const ProjectedScene b = project_scene(mesh, view, known);
    EXPECT_EQ(a.culled_faces, back);
    EXPECT_EQ(b.culled_faces, back);
    EXPECT_GT(a.clipped_faces, 0);  // the tetrahedron around the eye
    ASSERT_EQ(a.triangles.size(), b.triangles.size());
    for (std::size_t k = 0; k < a.triangles.size(); ++k) {
      EXPECT_EQ(a.triangles[k].face, b.triangles[k].face);
      EXPECT_EQ(a.triangles[k].p, b.triangles[k].p);
    }
  }
}

TEST(BspTree, IsBuiltOnceAndDrawnFromAnyEye) {
  // Given one tree over interpenetrating boxes (its polygons split),
  std::mt19937 rng(21);
  const meshing::Polyhedron mesh = test::random_boxes(rng, 10);
  std::vector<int> face_of;
  const BspTree tree(fan(mesh, face_of));
  EXPECT_GT(tree.split_count(), 0u);
  // When it is drawn from eyes all around (one orthographic, one inside),
  for (const Camera& c : cameras_around()) {
    SCOPED_TRACE(glm::length(c.eye));
    const View view = make_view(c);
    SolverStats stats;
    const VisibilityBuffer got = tree.draw(view, stats);
    // Then each view shows the z-buffer's faces.
    EXPECT_EQ(wrong_faces(mesh, view, got, face_of), 0);
    EXPECT_EQ(stats.get("nodes_visited"), tree.node_count());
  }
}

TEST(RayCasting, OneHierarchyServesEveryView) {
  std::mt19937 rng(22);
  const meshing::Polyhedron mesh = test::random_boxes(rng, 10);
  std::vector<int> face_of;
  const Bvh bvh(fan(mesh, face_of));
  for (const Camera& c : cameras_around()) {
    SCOPED_TRACE(glm::length(c.eye));
    const View view = make_view(c);
    SolverStats stats;
    EXPECT_EQ(wrong_faces(mesh, view, cast_rays(bvh, view, stats), face_of), 0);
    EXPECT_EQ(stats.get("rays"), std::uint64_t(c.width) * std::uint64_t(c.height));
  }
}

// 3000 triangles with corners within `size` of centres in [-3, 3]^3.
std::vector<std::array<glm::dvec3, 3>> random_triangles(std::mt19937& rng, double size) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<std::array<glm::dvec3, 3>> triangles;
  for (int i = 0; i < 3000; ++i) {
    const glm::dvec3 c(3.0 * u(rng), 3.0 * u(rng), 3.0 * u(rng));
    triangles.push_back({c + size * glm::dvec3(u(rng), u(rng), u(rng)),
                         c + size * glm::dvec3(u(rng), u(rng), u(rng)),
                         c + size * glm::dvec3(u(rng), u(rng), u(rng))});
  }
  return triangles;
}

TEST(Bvh, FindsTheNearestTriangleAsBruteForceDoes) {
  // Given random triangles and random rays,
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto triangles = random_triangles(rng, 0.2);
  const Bvh bvh(triangles);
  EXPECT_LE(bvh.depth(), 40);
  // Then each ray's hit is the nearest of a Moller-Trumbore test of every
  // triangle (the same t to rounding, the same triangle but for near ties),
  // and a ray is occluded exactly when it has a hit.
  RayStats stats;
  int hits = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    SCOPED_TRACE(trial);
    Ray ray;
    ray.origin = {4.0 * u(rng), 4.0 * u(rng), 4.0 * u(rng)};
    ray.direction = glm::dvec3(u(rng), u(rng), u(rng)) - 0.2 * ray.origin;
    double best = 1e300;
    int best_k = -1;
    for (std::size_t k = 0; k < triangles.size(); ++k) {
      const auto& t = triangles[k];
      const glm::dvec3 e1 = t[1] - t[0], e2 = t[2] - t[0], p = glm::cross(ray.direction, e2);
      const double det = glm::dot(e1, p);
      if (std::abs(det) < 1e-14) continue;
      const glm::dvec3 s = ray.origin - t[0], q = glm::cross(s, e1);
      const double a = glm::dot(s, p) / det, b = glm::dot(ray.direction, q) / det;
      const double tt = glm::dot(e2, q) / det;
      if (a < 0 || b < 0 || a + b > 1 || tt < 0) continue;
      if (tt < best) {
        best = tt;
        best_k = static_cast<int>(k);
      }
    }
    const auto hit = bvh.intersect(ray, stats);
    ASSERT_EQ(hit.has_value(), best_k >= 0);
    RayStats any;
    EXPECT_EQ(bvh.occluded(ray, any), hit.has_value());  // the walk that stops at a first hit
    if (!hit) continue;
    ++hits;
    EXPECT_NEAR(hit->t, best, 1e-9 * (1.0 + best));
    if (int(hit->triangle) != best_k) {
      EXPECT_NEAR(hit->t, best, 1e-12 * (1.0 + best)) << "a different triangle, not at a tie";
    }
  }
  EXPECT_GT(hits, 200);
  // And far fewer triangles are tested than brute force would.
  EXPECT_LT(stats.triangles, 2000u * triangles.size() / 20);
}

// Given random triangles, and bundles of rays of every kind:
// coherent ones through a small patch from one eye (a block of pixels),
// scattered ones, rays with zero direction components, rays that miss the
// root's box, and bundles of 1 to 150 rays,
// Then the walks shared by up to 64 rays find, for each ray, what its own
// walk finds, bit for bit, and whether it is blocked.
TEST(Bvh, RaysWalkedTogetherFindWhatEachFindsAlone) {
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Bvh bvh(random_triangles(rng, 0.3));
  int compared = 0, hits = 0;
  for (int bundle = 0; bundle < 60; ++bundle) {
    const std::size_t n = bundle == 0 ? 1 : bundle == 1 ? 150 : 1 + bundle % 64;
    std::vector<Ray> rays(n);
    const glm::dvec3 eye(6.0 * u(rng), 6.0 * u(rng), 6.0 * u(rng));
    const glm::dvec3 aim(u(rng), u(rng), u(rng));
    for (std::size_t r = 0; r < n; ++r) {
      Ray& ray = rays[r];
      switch (bundle % 4) {
        case 0:  // coherent: one eye, a small patch
          ray.origin = eye;
          ray.direction = aim - eye + 0.05 * glm::dvec3(u(rng), u(rng), u(rng));
          break;
        case 1:  // scattered
          ray.origin = {4.0 * u(rng), 4.0 * u(rng), 4.0 * u(rng)};
          ray.direction = glm::dvec3(u(rng), u(rng), u(rng)) - 0.2 * ray.origin;
          break;
        case 2:  // along the axes, from inside
          ray.origin = {2.0 * u(rng), 2.0 * u(rng), 2.0 * u(rng)};
          ray.direction = glm::dvec3(0.0);
          ray.direction[r % 3] = u(rng) < 0 ? -1.0 : 1.0;
          break;
        default:  // half of them far beside the scene
          ray.origin = eye + (r % 2 ? glm::dvec3(100.0, 0, 0) : glm::dvec3(0.0));
          ray.direction = aim - eye + 0.2 * glm::dvec3(u(rng), u(rng), u(rng));
          ray.t_max = 5.0 + 10.0 * (u(rng) + 1.0);
      }
    }
    std::vector<std::optional<RayHit>> together(n);
    std::vector<char> blocked(n);
    RayStats stats;
    bvh.intersect(rays, together, stats);
    bvh.occluded(rays, blocked, stats);
    for (std::size_t r = 0; r < n; ++r) {
      const auto alone = bvh.intersect(rays[r], stats);
      ASSERT_EQ(together[r].has_value(), alone.has_value()) << bundle << " " << r;
      EXPECT_EQ(bool(blocked[r]), bvh.occluded(rays[r], stats)) << bundle << " " << r;
      ++compared;
      if (!alone) continue;
      ++hits;
      EXPECT_EQ(together[r]->triangle, alone->triangle);
      EXPECT_EQ(together[r]->t, alone->t);
    }
  }
  EXPECT_GT(hits, compared / 4);
  EXPECT_LT(hits, compared);
}

// Given a grid of 8 x 8 unit squares, two triangles each, in the plane
// z = 0 (every box flat along z, and boxes meeting along the grid lines),
// Then every ray aimed at an inner grid point, edge midpoint or cell centre
// hits the plane there, whatever its direction (straight down, with two
// direction components zero, or slanted) and however far its origin (1 or
// 10^4 away, beside coordinates of 10^3): the slab tests never lose a box
// that a ray meets on its boundary, and the triangles around a point (the
// watertight test) leave no gap there. Straight down, the points of the
// grid's outer edge are hit too (a slanted ray through an outer corner may
// pass beside it).
TEST(Bvh, RaysThroughBoxBoundariesAlwaysHit) {
  for (const double offset : {0.0, 1000.0}) {
    std::vector<std::array<glm::dvec3, 3>> triangles;
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 8; ++i) {
        const glm::dvec3 a(offset + i, j, 0), b(offset + i + 1, j, 0), c(offset + i + 1, j + 1, 0),
            d(offset + i, j + 1, 0);
        triangles.push_back({a, b, c});
        triangles.push_back({a, c, d});
      }
    const Bvh bvh(triangles);
    RayStats stats;
    int rays = 0;
    for (int j = 1; j < 16; ++j)
      for (int i = 1; i < 16; ++i) {
        const glm::dvec3 target(offset + 0.5 * i, 0.5 * j, 0.0);
        for (const glm::dvec3 direction :
             {glm::dvec3(0, 0, -1), glm::dvec3(0.3, -0.2, -1), glm::dvec3(-1, 0, -0.01)})
          for (const double distance : {1.0, 1e4}) {
            Ray ray;
            ray.origin = target - distance * direction;
            ray.direction = direction;
            const auto hit = bvh.intersect(ray, stats);
            ++rays;
            ASSERT_TRUE(hit.has_value()) << "offset " << offset << " at " << target.x << ", "
                                         << target.y << " from " << distance;
            EXPECT_NEAR(hit->t, distance, 1e-6 * distance);
            EXPECT_TRUE(bvh.occluded(ray, stats));
          }
      }
    EXPECT_EQ(rays, 15 * 15 * 6);
    // Straight down (the slab tests' zero components), the outer edge too:
    // such a ray lies in the planes of the boxes it runs along, the root's
    // among them.
    for (int j = 0; j <= 16; ++j)
      for (int i = 0; i <= 16; ++i) {
        Ray ray;
        ray.origin = {offset + 0.5 * i, 0.5 * j, 1.0};
        ray.direction = {0, 0, -1};
        const auto hit = bvh.intersect(ray, stats);
        ASSERT_TRUE(hit.has_value()) << "offset " << offset << " at " << i << ", " << j;
        EXPECT_EQ(hit->t, 1.0);
      }
  }
}

// Given a grid of 64 x 64 unit squares, two triangles each, as a mesh gives
// them (each corner shared by up to six triangles, bit for bit),
// Then the tree holds fewer bytes than the triangles' corners alone would
// take (72 bytes a triangle): its leaves keep each shared corner once. And
// a ray down through each cell's centre meets one of the cell's triangles.
TEST(Bvh, LeavesKeepEachSharedCornerOnce) {
  constexpr int n = 64;
  std::vector<std::array<glm::dvec3, 3>> triangles;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      auto at = [](int x, int y) {  // a surface, not a plane
        return glm::dvec3(x, y, 0.25 * std::sin(0.3 * x) * std::cos(0.2 * y));
      };
      const glm::dvec3 a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      triangles.push_back({a, b, c});
      triangles.push_back({a, c, d});
    }
  const Bvh bvh(triangles);
  EXPECT_EQ(bvh.triangle_count(), triangles.size());
  EXPECT_LT(bvh.memory_bytes(), triangles.size() * sizeof(triangles[0]));
  RayStats stats;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      Ray ray;
      ray.origin = {i + 0.3, j + 0.6, 5.0};
      ray.direction = {0, 0, -1};
      const auto hit = bvh.intersect(ray, stats);
      ASSERT_TRUE(hit.has_value()) << i << ", " << j;
      EXPECT_EQ(hit->triangle, std::uint32_t(2 * (j * n + i) + 1));  // above the diagonal
      const auto& t = triangles[hit->triangle];
      EXPECT_GE(5.0 - hit->t, std::min({t[0].z, t[1].z, t[2].z}) - 1e-12);
      EXPECT_LE(5.0 - hit->t, std::max({t[0].z, t[1].z, t[2].z}) + 1e-12);
    }
}

// Given 300 copies of one triangle (whose centres no bin can split, so the
// ranges split at the median), beside 20 triangles whose corners are not
// finite,
// Then it builds over all of them, a ray through the copies meets the copy
// of lowest index, and no ray meets a triangle that is not finite.
TEST(Bvh, CoincidentAndNonFiniteTrianglesBuildAndAreMetAsTheyShouldBe) {
  std::vector<std::array<glm::dvec3, 3>> triangles(
      300, {glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0)});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 20; ++k)
    triangles.push_back(
        {glm::dvec3(k % 2 ? nan : inf, 0, 0.5), glm::dvec3(1, 0, 0.5), glm::dvec3(0, 1, 0.5)});
  triangles.insert(triangles.begin() + 7, triangles.back());  // one among the copies too
  const Bvh bvh(triangles);
  EXPECT_EQ(bvh.triangle_count(), triangles.size());
  RayStats stats;
  for (const glm::dvec3 at : {glm::dvec3(0.25, 0.25, 0), glm::dvec3(0.1, 0.7, 0)}) {
    Ray ray;
    ray.origin = at + glm::dvec3(0, 0, 2);
    ray.direction = {0, 0, -1};
    const auto hit = bvh.intersect(ray, stats);
    ASSERT_TRUE(hit.has_value());
    EXPECT_EQ(hit->triangle, 0u);
    EXPECT_DOUBLE_EQ(hit->t, 2.0);
    EXPECT_TRUE(bvh.occluded(ray, stats));
  }
  Ray beside;
  beside.origin = {0.9, 0.9, 2};
  beside.direction = {0, 0, -1};
  EXPECT_FALSE(bvh.intersect(beside, stats).has_value());
}

// Given no triangles, three (one leaf), and two far-apart flat clusters of
// a leaf's most triangles that each fill a unit square (a root over two
// leaves),
// Then the surface area heuristic's costs are 0, 3 triangles, and one node
// plus each leaf's triangles weighted by the square's area over the root
// box's (101 x 1).
TEST(Bvh, SahCostWeighsLeavesByTheirAreaOverTheRoots) {
  EXPECT_EQ(Bvh().sah_cost().nodes, 0.0);
  EXPECT_EQ(Bvh().sah_cost().triangles, 0.0);
  using Triangle = std::array<glm::dvec3, 3>;
  const std::vector<Triangle> three(
      3, Triangle{glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0)});
  EXPECT_EQ(Bvh(three).sah_cost().nodes, 0.0);
  EXPECT_EQ(Bvh(three).sah_cost().triangles, 3.0);
  std::vector<Triangle> clusters;
  for (const double x : {0.0, 100.0})
    for (int k = 0; k < Bvh::kLeafSize / 2; ++k) {
      clusters.push_back({glm::dvec3(x, 0, 0), glm::dvec3(x + 1, 0, 0), glm::dvec3(x + 1, 1, 0)});
      clusters.push_back({glm::dvec3(x, 0, 0), glm::dvec3(x + 1, 1, 0), glm::dvec3(x, 1, 0)});
    }
  const Bvh::SahCost cost = Bvh(clusters).sah_cost();
  EXPECT_DOUBLE_EQ(cost.nodes, 1.0);
  EXPECT_DOUBLE_EQ(cost.triangles, 2.0 * Bvh::kLeafSize / 101.0);
}

TEST(EverySolver, GivesIdenticalPixelsWhereEdgesPassThroughPixelCentres) {
  // Given a fan of triangles, laid out directly in image coordinates, whose
  // shared edges run through rows, columns and diagonals of pixel centres,
  Camera camera;
  camera.projection = Projection::orthographic;
  camera.ortho_height = 2.0;
  camera.width = camera.height = 16;
  ProjectedScene scene;
  scene.view = make_view(camera);
  const glm::dvec3 centre(8.5, 8.5, 1.0);
  const std::array<glm::dvec2, 8> ring = {{{14.5, 8.5},
                                           {14.5, 14.5},
                                           {8.5, 14.5},
                                           {2.5, 14.5},
                                           {2.5, 8.5},
                                           {2.5, 2.5},
                                           {8.5, 2.5},
                                           {14.5, 2.5}}};
  for (int k = 0; k < 8; ++k) {
    ProjectedTriangle t;
    const glm::dvec2 a = ring[k], b = ring[(k + 1) % 8];
    t.p = {centre, glm::dvec3(a, 1.0 + 0.01 * k), glm::dvec3(b, 1.0 + 0.01 * (k + 1))};
    if (orient2d(glm::dvec2(t.p[0]), glm::dvec2(t.p[1]), glm::dvec2(t.p[2])) < 0)
      std::swap(t.p[1], t.p[2]);
    t.plane = depth_plane(t.p[0], t.p[1], t.p[2]);
    t.face = k;
    scene.triangles.push_back(t);
  }
  SolverStats reference_stats;
  const VisibilityBuffer want = solve_z_buffer(scene, reference_stats);
  // Then every centre inside the fan's square is covered, by exactly one triangle,
  int covered = 0;
  for (const std::int32_t k : want.triangle) covered += k >= 0;
  EXPECT_EQ(covered, 12 * 12);
  // and every solver that scan-converts the scene's own triangles with the
  // shared fill rule names the same triangle at every pixel (the BSP tree and
  // the ray caster work from the triangles taken back into space).
  for (const auto& solver : hidden_surface_solvers()) {
    if (solver.name == "bsp" || solver.name == "raycast") continue;
    SCOPED_TRACE(solver.name);
    SolverStats stats;
    const VisibilityBuffer got = solver.solve(scene, stats);
    EXPECT_TRUE(got.triangle == want.triangle);
    if (solver.name == "warnock") {
      EXPECT_GT(stats.get("pixel_windows"), 0u) << "centres on edges are decided pixel by pixel";
    }
  }
}

TEST(ScanConvert, CoversEachPixelCentreOfASharedEdgeOnce) {
  // Given a fan of triangles around a point, with edges through pixel centres,
  const glm::dvec2 centre(8.5, 8.5);
  std::vector<int> count(16 * 16, 0);
  const PixelRect clip{0, 0, 16, 16};
  for (int k = 0; k < 8; ++k) {
    const double a0 = k * M_PI / 4, a1 = (k + 1) * M_PI / 4;
    const glm::dvec2 p0 = centre + 7.0 * glm::dvec2(std::cos(a0), std::sin(a0));
    const glm::dvec2 p1 = centre + 7.0 * glm::dvec2(std::cos(a1), std::sin(a1));
    // When each is scan-converted (half of them as polygons),
    auto add = [&](int row, int x0, int x1) {
      for (int x = x0; x < x1; ++x) ++count[row * 16 + x];
    };
    if (k % 2 == 0) {
      scan_convert_triangle(centre, p0, p1, clip, add);
    } else {
      const std::vector<glm::dvec2> polygon = {centre, p0, p1};
      scan_convert_polygon(polygon, clip, add);
    }
  }
  // Then no pixel is covered twice, and the centre pixel once.
  for (int c : count) EXPECT_LE(c, 1);
  EXPECT_EQ(count[8 * 16 + 8], 1);
}

TEST(ScanConvert, FollowsTheTopLeftRule) {
  // The square [1, 3]^2 has centres on all four edges: left and top are in.
  const std::vector<glm::dvec2> square = {{1.5, 1.5}, {3.5, 1.5}, {3.5, 3.5}, {1.5, 3.5}};
  std::vector<std::pair<int, int>> pixels;
  scan_convert_polygon(square, {0, 0, 8, 8}, [&](int row, int x0, int x1) {
    for (int x = x0; x < x1; ++x) pixels.emplace_back(x, row);
  });
  const std::vector<std::pair<int, int>> want = {{1, 1}, {2, 1}, {1, 2}, {2, 2}};
  EXPECT_EQ(pixels, want);
}

TEST(ScanConvert, PolygonsAndTrianglesGiveTheSamePixels) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-4.0, 36.0);
  for (int trial = 0; trial < 200; ++trial) {
    SCOPED_TRACE(trial);
    const std::vector<glm::dvec2> t = {{u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)}};
    // The same triangle through both entry points: as a triangle, and as a
    // quad with a repeated corner (the general crossing-list path).
    std::vector<int> a, b;
    const PixelRect clip{0, 0, 32, 32};
    scan_convert_triangle(t[0], t[1], t[2], clip, [&](int r, int x0, int x1) {
      a.insert(a.end(), {r, x0, x1});
    });
    const std::vector<glm::dvec2> quad = {t[0], t[1], t[2], t[2]};
    scan_convert_polygon(quad, clip, [&](int r, int x0, int x1) {
      b.insert(b.end(), {r, x0, x1});
    });
    EXPECT_EQ(a, b);
  }
}

TEST(SolverWork, RefusesPastItsLimitWithAClearMessage) {
  EXPECT_NO_THROW(check_solver_work("depth-sort", 10, 10, "polygon comparisons", 5));
  try {
    check_solver_work("depth-sort", 11, 10, "polygon comparisons", 5);
    FAIL() << "no refusal";
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(),
                 "depth-sort: more than 10 polygon comparisons for 5 triangles; this solver is "
                 "quadratic in the worst case: use zbuffer, scanline, warnock or raycast for a "
                 "scene this large");
  }
}

}  // namespace
}  // namespace sightline::visibility
