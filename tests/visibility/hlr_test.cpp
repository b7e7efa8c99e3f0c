// The visible-line algorithms against hand-worked scenes, against each other,
// and against the brute-force sampling reference of tests/support.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include <gtest/gtest.h>

#include "core/input_error.h"
#include "meshing/heightfield.h"
#include "meshing/mesh_file.h"
#include "meshing/teapot.h"
#include "meshing/tessellate_surface.h"
#include "tests/support/hidden_line_reference.h"
#include "tests/support/scenes.h"
#include "visibility/appel.h"
#include "visibility/contour_lines.h"
#include "visibility/edge_selection.h"
#include "visibility/hatching.h"
#include "visibility/intersection_lines.h"
#include "visibility/roberts.h"
#include "visibility/world.h"

namespace sightline::visibility {
namespace {

using meshing::Polyhedron;

View top_view() {
  Camera c;
  c.eye = {0, 0, 10};
  c.target = {0, 0, 0};
  c.up = {0, 1, 0};
  c.projection = Projection::orthographic;
  c.ortho_height = 8.0;
  c.width = c.height = 800;  // 100 pixels per unit
  return make_view(c);
}

// Given two 4x4x1 boxes seen from straight above, the upper one over a
// quarter of the lower one,
// When the feature edges are drawn,
// Then the upper box's top square (1600 px) and three quarters of the lower
// box's top square (1200 px) are visible, and the two bottom squares (which
// coincide in the image with the tops, 1600 px each, hidden by their own top
// faces) and the covered quarter of the lower top (400 px) are hidden. The
// side faces are edge-on.
Polyhedron stacked_boxes() {
  Polyhedron mesh;
  test::add_box(mesh, {-2, -2, 0}, {2, 2, 1});
  test::add_box(mesh, {0, 0, 2}, {4, 4, 3});
  return mesh;
}

TEST(HiddenLines, StackedBoxesFromAboveMatchTheHandWorkedLengths) {
  const Polyhedron mesh = stacked_boxes();
  for (bool cull : {true, false}) {
    HlrOptions options;
    options.scene.cull_back_faces = cull;
    options.keep_hidden = true;
    for (const auto& d :
         {draw_appel(mesh, top_view(), options), draw_roberts(mesh, top_view(), options)}) {
      EXPECT_NEAR(d.stats.visible_length, 1600.0 + 1200.0, 1e-9 * 6400);
      EXPECT_NEAR(d.stats.hidden_length, 1600.0 + 1600.0 + 400.0, 1e-9 * 6400);
    }
  }
}

// Given a 2x2x1 box on a 6x6 floor seen orthographically from 45 degrees
// above the -y direction, the side faces x = +-1 edge-on,
// Then visible: the top's four edges (2 + 2 + sqrt2 + sqrt2 units), the front
// verticals (1/sqrt2 each), the front bottom edge (2, in the floor's plane and
// so not hidden by it) and the floor's outline (6 + 6 + 3 sqrt2 + 3 sqrt2);
// hidden: the side bottom edges (sqrt2 each) and the back verticals (1/sqrt2
// each). 100 pixels per unit.
TEST(HiddenLines, BoxOnAFloorMatchesTheHandWorkedLengths) {
  Polyhedron mesh;
  test::add_box(mesh, {-1, -1, 0}, {1, 1, 1});
  test::add_floor(mesh, 3.0);
  Camera c;
  c.eye = {0, -10, 10};
  c.target = {0, 0, 0};
  c.up = {0, 0, 1};
  c.projection = Projection::orthographic;
  c.ortho_height = 8.0;
  c.width = c.height = 800;
  const View view = make_view(c);
  const double r2 = std::sqrt(2.0);
  HlrOptions options;
  options.keep_hidden = true;
  for (const auto& d : {draw_appel(mesh, view, options), draw_roberts(mesh, view, options)}) {
    EXPECT_NEAR(d.stats.visible_length, 100.0 * (18.0 + 9.0 * r2), 1e-9 * 3000);
    EXPECT_NEAR(d.stats.hidden_length, 100.0 * 3.0 * r2, 1e-9 * 3000);
  }
}

// The per-edge check against the sampling reference: every sample whose
// reference classification is clear (away from the boundaries of faces in
// the image, where the closed projection decides) must agree with Appel.
struct Agreement {
  int samples = 0, disagreements = 0;
  std::size_t ray_tests = 0, edges = 0;
};

Agreement compare_segments_with_reference(const Polyhedron& mesh, const View& view,
                                          const ProjectedScene& scene,
                                          std::span<const WorldSegment> edges, int per_edge) {
  AppelScratch scratch;
  std::vector<QiRun> runs;
  Agreement result;
  bool previous_done = false;  // edges come in chains; the QI is carried along them
  for (const auto& e : edges) {
    const glm::dvec3 va = view.to_view(e.a), vb = view.to_view(e.b);
    const bool whole = View::distance(va) >= view.near && View::distance(vb) >= view.near;
    const bool continues = e.continues && previous_done;
    previous_done = whole;
    if (!whole) continue;
    const glm::dvec3 a = view.to_image(va), b = view.to_image(vb);
    const glm::dvec2 a2(a), b2(b);
    scratch.quantitative_invisibility(
        scene, {a, b, e.face0, e.face1, e.vertex_a, e.vertex_b, continues}, runs);
    if (glm::length(b2 - a2) < 1e-6) continue;
    for (int k = 0; k < per_edge; ++k) {
      const double s = (k + 0.5) / per_edge;
      const glm::dvec3 p = e.a + s * (e.b - e.a);
      // Clear cases only: hidden even with every triangle shrunk a little,
      // or visible even with every triangle grown a little.
      const bool hidden_inner = test::reference_hidden(mesh, view, p, e.face0, e.face1, 1e-7);
      const bool hidden_outer = test::reference_hidden(mesh, view, p, e.face0, e.face1, -1e-7);
      if (hidden_inner != hidden_outer) continue;
      const glm::dvec2 q(view.to_image(view.to_view(p)));
      const double t = glm::dot(q - a2, b2 - a2) / glm::dot(b2 - a2, b2 - a2);
      // Skip samples within 1e-6 of a change of QI (the reference samples
      // points, the algorithm finds the exact change).
      bool near_change = false;
      int qi = 0;
      for (const auto& r : runs) {
        if (std::abs(t - r.t0) < 1e-6 || std::abs(t - r.t1) < 1e-6) near_change = true;
        if (t >= r.t0 && t <= r.t1) qi = r.qi;
      }
      if (near_change) continue;
      ++result.samples;
      if ((qi > 0) != hidden_inner) {
        ++result.disagreements;
        if (std::getenv("SIGHTLINE_DEBUG_HLR")) {
          std::fprintf(stderr,
                       "edge (%g %g %g)-(%g %g %g) faces %d %d kind %d t=%.9g qi=%d ref=%d runs:",
                       e.a.x, e.a.y, e.a.z, e.b.x, e.b.y, e.b.z, e.face0, e.face1, int(e.kind), t,
                       qi, int(hidden_inner));
          for (const auto& r : runs) std::fprintf(stderr, " [%.6g %.6g]=%d", r.t0, r.t1, r.qi);
          std::fprintf(stderr, "\n");
        }
      }
    }
  }
  result.ray_tests = scratch.ray_tests();
  result.edges = edges.size();
  return result;
}

Agreement compare_with_reference(const Polyhedron& mesh, const View& view,
                                 const EdgeSelectionOptions& edge_options, int per_edge) {
  const ProjectedScene scene = project_scene(mesh, view);
  const auto edges = select_edges(mesh, scene.facing, edge_options);
  return compare_segments_with_reference(mesh, view, scene, edges, per_edge);
}

// Contour lines lie on their faces, which never hide them; the terrain's own
// ridges and the boxes on it do. Low views of a rough terrain with boxes
// standing on it, against the sampling reference.
TEST(HiddenLines, ContourLinesAgreeWithTheSamplingReference) {
  int samples = 0;
  for (int seed = 1; seed <= 6; ++seed) {
    SCOPED_TRACE(seed);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    meshing::Raster heights(17, 17, 1);
    for (auto& z : heights.values) z = float(0.15 * u(rng));
    Polyhedron mesh = meshing::heightfield_mesh(heights, {{0, 0}, {2, 2, 1}, seed % 2 == 0});
    const auto terrain_faces = static_cast<std::uint32_t>(mesh.n_faces());
    test::add_box(mesh, {-0.4, -0.3, -0.2}, {0.3, 0.4, 0.5});
    Camera c;
    const double azimuth = 3.2 * u(rng);
    c.eye = {4.0 * std::cos(azimuth), 4.0 * std::sin(azimuth), 0.8 + 0.3 * u(rng)};
    c.target = {0, 0, 0};
    c.fov = 50.0;
    const View view = make_view(c);
    const ProjectedScene scene = project_scene(mesh, view);
    const auto contours = contour_lines(mesh, 0, terrain_faces, {0.05, 0.0});
    const Agreement a = compare_segments_with_reference(mesh, view, scene, contours, 6);
    samples += a.samples;
    EXPECT_EQ(a.disagreements, 0);
  }
  EXPECT_GT(samples, 3000);
}

// A view of the teapot from a random direction (below it as well as above),
// 9 units from its middle.
View random_teapot_view(int seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Camera c;
  c.eye = 9.0 * glm::normalize(glm::dvec3(u(rng), u(rng), 0.2 + u(rng)));
  c.target = {0, 0, 1.2};
  c.fov = 40.0;
  return make_view(c);
}

// Iso-parameter lines are edges of the tessellation drawn whichever way
// their faces turn: those on the back of the teapot are hidden by its front,
// those on the inside of its lid's flange by the rim. Random eyes all round,
// against the sampling reference.
TEST(HiddenLines, IsoLinesAgreeWithTheSamplingReference) {
  meshing::TessellationOptions t;
  t.iso_u = t.iso_v = 4;
  meshing::TessellationReport report;
  const Polyhedron mesh = meshing::tessellate(meshing::teapot(), t, &report);
  World world = borrow_world(mesh);
  world.objects[0].iso_edges = report.iso_edges;
  int samples = 0;
  for (int seed = 1; seed <= 3; ++seed) {
    SCOPED_TRACE(seed);
    const View view = random_teapot_view(seed);
    const ProjectedScene scene = project_scene(mesh, view);
    std::vector<WorldSegment> iso;
    for (const WorldSegment& s : world_lines(world, scene.facing))
      if (s.kind == EdgeKind::iso) iso.push_back(s);
    ASSERT_GT(iso.size(), 500u);
    const Agreement a = compare_segments_with_reference(mesh, view, scene, iso, 2);
    samples += a.samples;
    EXPECT_EQ(a.disagreements, 0);
  }
  EXPECT_GT(samples, 3000);
}

// Intersection lines lie on the two faces that cross there, which never hide
// them; every other face does. Random boxes passing through each other,
// from random eyes, against the sampling reference.
TEST(HiddenLines, IntersectionLinesAgreeWithTheSamplingReference) {
  int samples = 0;
  for (int seed = 1; seed <= 8; ++seed) {
    SCOPED_TRACE(seed);
    std::mt19937 rng(seed);
    Polyhedron mesh = test::random_boxes(rng, 10);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Camera c;
    c.eye = 7.0 * glm::normalize(glm::dvec3(u(rng), u(rng), u(rng)));
    c.target = {0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng)};
    c.fov = 50.0;
    if (seed % 3 == 0) {
      c.projection = Projection::orthographic;
      c.ortho_height = 6.0;
    }
    const View view = make_view(c);
    const ProjectedScene scene = project_scene(mesh, view);
    const auto lines = intersection_lines(mesh);
    const Agreement a = compare_segments_with_reference(mesh, view, scene, lines, 12);
    samples += a.samples;
    EXPECT_EQ(a.disagreements, 0);
  }
  EXPECT_GT(samples, 2000);
}

// Hatch strokes lie on their faces: those on the teapot's lid are hidden
// only by its rim and knob, those on its body by the spout and the handle,
// those on its back by its front. Random eyes, against the sampling
// reference.
TEST(HiddenLines, HatchStrokesAgreeWithTheSamplingReference) {
  const Polyhedron mesh = meshing::tessellate(meshing::teapot());
  HatchOptions hatch;
  hatch.spacing = 24.0;
  int samples = 0;
  for (int seed = 1; seed <= 2; ++seed) {
    SCOPED_TRACE(seed);
    const View view = random_teapot_view(seed);
    const ProjectedScene scene = project_scene(mesh, view);
    const auto strokes = hatch_lines(borrow_world(mesh), scene, hatch, 0);
    ASSERT_GT(strokes.size(), 300u);
    const Agreement a = compare_segments_with_reference(mesh, view, scene, strokes, 1);
    samples += a.samples;
    EXPECT_EQ(a.disagreements, 0);
  }
  EXPECT_GT(samples, 600);
}

TEST(HiddenLines, AppelAgreesWithTheSamplingReferenceOnRandomBoxes) {
  for (int seed = 1; seed <= 12; ++seed) {
    SCOPED_TRACE(seed);
    std::mt19937 rng(seed);
    const Polyhedron mesh = test::random_boxes(rng, 6);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Camera c;
    c.eye = 7.0 * glm::normalize(glm::dvec3(u(rng), u(rng), u(rng)));
    c.target = {0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng)};
    c.up = {0, 0, 1};
    c.fov = 50.0;
    if (seed % 3 == 0) {
      c.projection = Projection::orthographic;
      c.ortho_height = 6.0;
    }
    const View view = make_view(c);
    const Agreement a = compare_with_reference(mesh, view, {true, 30.0}, 40);
    EXPECT_GT(a.samples, 500);
    EXPECT_EQ(a.disagreements, 0);
  }
}

TEST(HiddenLines, RobertsAndAppelAgreeOnConvexScenes) {
  for (int seed = 1; seed <= 12; ++seed) {
    SCOPED_TRACE(seed);
    std::mt19937 rng(100 + seed);
    Polyhedron mesh = test::random_boxes(rng, 5);
    test::add_floor(mesh, 4.0, -2.5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Camera c;
    c.eye = glm::dvec3(7.0 * u(rng), 7.0 * u(rng), 4.0 + 3.0 * std::abs(u(rng)));
    c.target = {0, 0, 0};
    c.fov = 45.0;
    const View view = make_view(c);
    HlrOptions options;
    options.edges.all_edges = seed % 2 == 0;
    options.keep_hidden = true;
    const LineDrawing a = draw_appel(mesh, view, options);
    const LineDrawing r = draw_roberts(mesh, view, options);
    const double total = a.stats.visible_length + a.stats.hidden_length;
    EXPECT_NEAR(total, r.stats.visible_length + r.stats.hidden_length, 1e-9 * total);
    EXPECT_NEAR(a.stats.visible_length, r.stats.visible_length, 1e-6 * total);
  }
}

TEST(HiddenLines, AppelAgreesWithTheSamplingReferenceOnTheTeapot) {
  meshing::TessellationOptions t;
  t.grid_u = t.grid_v = 5;
  const Polyhedron mesh = meshing::tessellate(meshing::teapot(), t);
  const glm::dvec3 eyes[] = {{9, -12, 6}, {-12, -4, 3}, {0, 10, 12}, {3, 2, -12}};
  for (const auto& eye : eyes) {
    SCOPED_TRACE(eye.x);
    Camera c;
    c.eye = eye;
    c.target = {0.2, 0, 1.5};
    c.fov = 30.0;
    const Agreement a = compare_with_reference(mesh, make_view(c), {false, 30.0}, 12);
    EXPECT_GT(a.samples, 1000);
    EXPECT_EQ(a.disagreements, 0);
    // Along the silhouettes the QI is carried from edge to edge: most edges
    // need no ray test of their own.
    EXPECT_LT(a.ray_tests, a.edges / 2) << a.ray_tests << " of " << a.edges;
  }
}

// Objects resting on a floor, not welded to it: boxes standing on a grid of
// unit squares, placed where their bottom edges meet the floor's grid lines
// at single points, run along them, or put their corners on the grid's
// vertices, turned about z or not, and standing apart, touching or passing
// through each other; every edge of the scene drawn, seen from random eyes
// above the floor. Their edges touch other components' faces and edges in
// space, where the faces on either side of an edge need not hide alike.
TEST(HiddenLines, BoxesStandingOnAFloorGridAgreeWithTheReference) {
  int samples = 0;
  for (int seed = 1; seed <= 40; ++seed) {
    SCOPED_TRACE(seed);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::uniform_int_distribution<int> pick(0, 3);
    Polyhedron mesh;
    test::add_floor_grid(mesh, 8);
    for (int b = 0; b < 3; ++b) {
      // Half sizes and centres on the grid's half steps (edges on grid lines,
      // corners on vertices, lines through the middle), or anywhere.
      const bool aligned = pick(rng) != 0;
      auto step = [&](double range) {
        return aligned ? 0.5 * std::round(2.0 * range * u(rng)) : range * u(rng);
      };
      const glm::dvec3 half(aligned ? 0.5 * (1 + pick(rng) % 2) : 0.3 + 0.5 * std::abs(u(rng)),
                            aligned ? 0.5 * (1 + pick(rng) % 2) : 0.3 + 0.5 * std::abs(u(rng)),
                            0.3 + 0.6 * std::abs(u(rng)));
      const double angle = aligned ? 0.0 : 3.0 * u(rng);
      glm::dmat4 m = glm::translate(glm::dmat4(1.0), {step(1.5), step(1.5), 0.0});
      m = glm::rotate(m, angle, glm::dvec3(0, 0, 1));
      test::add_box(mesh, {-half.x, -half.y, 0.0}, half, m);
    }
    Camera c;
    const double azimuth = 3.2 * u(rng), elevation = 0.25 + 0.5 * std::abs(u(rng));
    c.eye = 8.0 * glm::dvec3(std::cos(azimuth) * std::cos(elevation),
                             std::sin(azimuth) * std::cos(elevation), std::sin(elevation));
    c.target = {0.2 * u(rng), 0.2 * u(rng), 0.3};
    c.fov = 45.0;
    if (seed % 4 == 0) {
      c.projection = Projection::orthographic;
      c.ortho_height = 7.0;
    }
    const Agreement a = compare_with_reference(mesh, make_view(c), {true, 30.0}, 40);
    samples += a.samples;
    EXPECT_EQ(a.disagreements, 0);
  }
  EXPECT_GT(samples, 40 * 1000);
}

// Views from inside the scene: the eye among boxes on a floor, edges and faces
// crossing the near plane are clipped.
TEST(HiddenLines, ViewsFromInsideTheSceneAgreeWithTheReference) {
  std::mt19937 rng(7);
  Polyhedron mesh = test::random_boxes(rng, 10);
  test::add_floor(mesh, 5.0, -2.0);
  for (int k = 0; k < 4; ++k) {
    SCOPED_TRACE(k);
    Camera c;
    c.eye = {0.4 * k - 0.6, -0.3 * k, -1.5};
    c.target = c.eye + glm::dvec3(std::cos(k * 1.6), std::sin(k * 1.6), 0.1);
    c.fov = 100.0;
    c.near = 0.05;
    const Agreement a = compare_with_reference(mesh, make_view(c), {true, 30.0}, 30);
    EXPECT_GT(a.samples, 100);
    EXPECT_EQ(a.disagreements, 0);
  }
}

TEST(Roberts, RefusesANonConvexComponentAndSuggestsAppel) {
  meshing::TessellationOptions t;
  t.grid_u = t.grid_v = 4;
  const Polyhedron mesh = meshing::tessellate(meshing::teapot(), t);
  try {
    draw_roberts(mesh, top_view());
    FAIL() << "the teapot was accepted as convex";
  } catch (const core::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("mesh component 1 of"), std::string::npos) << m;
    EXPECT_NE(m.find("--algorithm appel"), std::string::npos) << m;
  }
}

TEST(EdgeSelection, ACubeSeenFromACornerHasSixSilhouettesAndThreeCreases) {
  Polyhedron mesh;
  test::add_box(mesh, {-1, -1, -1}, {1, 1, 1});
  Camera c;
  c.eye = {5, -6, 7};
  const View view = make_view(c);
  const auto facing = face_facing(mesh, view);
  const auto edges = select_edges(mesh, facing, {});
  int silhouettes = 0, creases = 0;
  for (const auto& e : edges) {
    silhouettes += e.kind == EdgeKind::silhouette;
    creases += e.kind == EdgeKind::crease;
  }
  EXPECT_EQ(silhouettes, 6);
  EXPECT_EQ(creases, 3);
  EXPECT_EQ(edges.size(), 9u);  // the three edges between back faces are never drawn
  // With a crease angle above 90 degrees only the silhouettes remain.
  EXPECT_EQ(select_edges(mesh, facing, {false, 95.0}).size(), 6u);
}

}  // namespace
}  // namespace sightline::visibility

namespace sightline::visibility {
namespace {

// Given an L-shaped face at height 1, listed from a vertex that cannot see
// the whole outline (a fan from it would cover the notch), and a floor edge
// under the notch and under the L,
// When drawn from straight above,
// Then the part under the notch is visible and the part under the L hidden.
TEST(HiddenLines, AConcaveFaceHidesOnlyWhatItCovers) {
  Polyhedron mesh;
  test::add_polygon(mesh, {{2, 1, 1}, {1, 1, 1}, {1, 2, 1}, {0, 2, 1}, {0, 0, 1}, {2, 0, 1}});
  test::add_polygon(mesh, {{1.5, 0.5, 0}, {1.6, 1.9, 0}, {1.4, 1.9, 0}});
  HlrOptions options;
  options.keep_hidden = true;
  const LineDrawing d = draw_appel(mesh, top_view(), options);
  // The floor triangle's long edges run from y = 0.5 to 1.9; y < 1 lies under the L.
  double hidden = 0.0;
  for (const auto& p : d.hidden) hidden += glm::length(p.b - p.a);
  const double long_edge = 100.0 * std::hypot(0.1, 1.4);
  EXPECT_NEAR(hidden, 2.0 * long_edge * (0.5 / 1.4), 1e-6);
}

}  // namespace
}  // namespace sightline::visibility

namespace sightline::visibility {
namespace {

// Given three quads that share one edge (a "book" of three pages), read from
// a file so that the welded mesh keeps the third page on vertices of its own,
// Then the shared edge is one non-manifold edge, drawn once.
TEST(EdgeSelection, AnEdgeOfThreeFacesIsOneNonManifoldEdge) {
  const std::string obj =
      "v 0 0 0\nv 0 0 1\nv 1 0 0\nv 1 0 1\nv 0 1 0\nv 0 1 1\nv -1 -1 0\nv -1 -1 1\n"
      "f 1 3 4 2\nf 1 2 6 5\nf 1 7 8 2\n";
  const Polyhedron mesh = meshing::mesh_from_bytes(obj, meshing::MeshFormat::obj, "book.obj");
  Camera c;
  c.eye = {3, -4, 5};
  c.target = {0, 0, 0.5};
  const View view = make_view(c);
  const auto edges = select_edges(mesh, face_facing(mesh, view), {});
  int shared = 0;
  for (const auto& e : edges) {
    const bool spine = std::abs(e.a.x) + std::abs(e.a.y) + std::abs(e.b.x) + std::abs(e.b.y) == 0.0;
    if (spine) {
      ++shared;
      EXPECT_EQ(e.kind, EdgeKind::non_manifold);
    }
  }
  EXPECT_EQ(shared, 1);
}

}  // namespace
}  // namespace sightline::visibility

namespace sightline::visibility {
namespace {

// Given a floor that reaches behind the eye, seen level from just above it,
// Then every drawn point lies below the horizon (the middle row): the parts
// behind the eye are clipped at the near plane, not wrapped over the top.
TEST(HiddenLines, LinesBehindTheEyeAreClippedNotWrapped) {
  Polyhedron mesh;
  test::add_floor(mesh, 5.0);
  Camera c;
  c.eye = {0.3, 0, 1};
  c.target = {0.3, 1, 1};
  c.fov = 90.0;
  c.width = c.height = 400;
  for (bool all : {false, true}) {
    HlrOptions options;
    options.edges.all_edges = all;
    const LineDrawing d = draw_appel(mesh, make_view(c), options);
    ASSERT_FALSE(d.visible.empty());
    for (const auto& p : d.visible) {
      EXPECT_GE(p.a.y, 200.0 - 1e-9);
      EXPECT_GE(p.b.y, 200.0 - 1e-9);
    }
  }
}

}  // namespace
}  // namespace sightline::visibility

namespace sightline::visibility {
namespace {

// Roberts' linear program against the sampling reference, edge by edge: a
// sample is hidden when some solid's hidden interval holds it.
TEST(Roberts, AgreesWithTheSamplingReferenceOnRandomBoxes) {
  for (int seed = 1; seed <= 8; ++seed) {
    SCOPED_TRACE(seed);
    std::mt19937 rng(200 + seed);
    Polyhedron mesh = test::random_boxes(rng, 6);
    test::add_floor(mesh, 4.0, -2.5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Camera c;
    c.eye = glm::dvec3(7.0 * u(rng), 7.0 * u(rng), 3.0 + 3.0 * std::abs(u(rng)));
    c.fov = 50.0;
    if (seed % 3 == 0) {
      c.projection = Projection::orthographic;
      c.ortho_height = 7.0;
    }
    const View view = make_view(c);
    const auto solids = convex_solids(mesh, view);
    const auto edges = select_edges(mesh, face_facing(mesh, view), {true, 30.0});
    int samples = 0, disagreements = 0;
    for (const auto& e : edges) {
      const glm::dvec3 a = view.to_image(view.to_view(e.a)), b = view.to_image(view.to_view(e.b));
      const glm::dvec2 a2(a), b2(b);
      if (glm::length(b2 - a2) < 1e-6) continue;
      std::vector<std::pair<double, double>> hidden;
      for (const auto& s : solids)
        if (auto h = hidden_by(s, a, b)) hidden.push_back(*h);
      for (int k = 0; k < 25; ++k) {
        const glm::dvec3 p = e.a + ((k + 0.5) / 25) * (e.b - e.a);
        const bool inner = test::reference_hidden(mesh, view, p, e.face0, e.face1, 1e-7);
        const bool outer = test::reference_hidden(mesh, view, p, e.face0, e.face1, -1e-7);
        if (inner != outer) continue;
        const glm::dvec2 q(view.to_image(view.to_view(p)));
        const double t = glm::dot(q - a2, b2 - a2) / glm::dot(b2 - a2, b2 - a2);
        bool near_end = false, roberts = false;
        for (const auto& [lo, hi] : hidden) {
          near_end = near_end || std::abs(t - lo) < 1e-6 || std::abs(t - hi) < 1e-6;
          roberts = roberts || (t > lo && t < hi);
        }
        if (near_end) continue;
        ++samples;
        disagreements += roberts != inner;
      }
    }
    EXPECT_GT(samples, 500);
    EXPECT_EQ(disagreements, 0);
  }
}

}  // namespace
}  // namespace sightline::visibility
