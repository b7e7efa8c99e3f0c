#include "visibility/intersection_lines.h"

#include <algorithm>
#include <array>
#include <cfenv>
#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "meshing/teapot.h"
#include "meshing/tessellate_surface.h"
#include "tests/support/scenes.h"
#include "visibility/intersecting_faces.h"

namespace sightline::visibility {
namespace {

using meshing::Polyhedron;

// A sphere of radius r about c as n x n/2 latitude-longitude cells (planar
// quads, triangles at the poles), every vertex on the sphere, outward.
void add_sphere(Polyhedron& mesh, const glm::dvec3& c, double r, int n) {
  const int rows = n / 2;
  auto at = [&](int i, int j) {
    const double theta = 2.0 * M_PI * i / n, phi = M_PI * j / rows;
    return c + r * glm::dvec3(std::sin(phi) * std::cos(theta), std::sin(phi) * std::sin(theta),
                              std::cos(phi));
  };
  std::vector<Polyhedron::VertexHandle> v;
  const auto top = mesh.add_vertex(meshing::to_openmesh(at(0, 0)));
  for (int j = 1; j < rows; ++j)
    for (int i = 0; i < n; ++i) v.push_back(mesh.add_vertex(meshing::to_openmesh(at(i, j))));
  const auto bottom = mesh.add_vertex(meshing::to_openmesh(at(0, rows)));
  auto ring = [&](int i, int j) { return v[std::size_t(j - 1) * n + (i % n)]; };
  for (int i = 0; i < n; ++i) {
    mesh.add_face({top, ring(i, 1), ring(i + 1, 1)});
    for (int j = 1; j + 1 < rows; ++j)
      mesh.add_face({ring(i, j), ring(i, j + 1), ring(i + 1, j + 1), ring(i + 1, j)});
    mesh.add_face({ring(i, rows - 1), bottom, ring(i + 1, rows - 1)});
  }
}

double total_length(const std::vector<WorldSegment>& pieces) {
  double length = 0.0;
  for (const auto& s : pieces) length += glm::length(s.b - s.a);
  return length;
}

// The distance from p to the nearest boundary edge of the mesh.
double distance_to_boundary(const Polyhedron& mesh, const glm::dvec3& p) {
  double best = INFINITY;
  for (auto h : mesh.halfedges()) {
    if (!h.is_boundary()) continue;
    const glm::dvec3 a = meshing::to_glm(mesh.point(h.from())),
                     b = meshing::to_glm(mesh.point(h.to()));
    const double t = std::clamp(glm::dot(p - a, b - a) / glm::dot(b - a, b - a), 0.0, 1.0);
    best = std::min(best, glm::length(a + t * (b - a) - p));
  }
  return best;
}

// Every end of a piece is the end of exactly one other piece, bit for bit,
// or lies on a boundary edge of the mesh (an open surface passing through
// another): the pieces form curves that close or end at boundaries. Returns
// the ends on boundaries.
int expect_closed_curves(const Polyhedron& mesh, const std::vector<WorldSegment>& pieces) {
  std::map<std::array<double, 3>, int> ends;
  for (const auto& s : pieces) {
    ++ends[{s.a.x, s.a.y, s.a.z}];
    ++ends[{s.b.x, s.b.y, s.b.z}];
  }
  int on_boundary = 0;
  for (const auto& [p, count] : ends) {
    if (count == 2) continue;
    const glm::dvec3 q(p[0], p[1], p[2]);
    EXPECT_EQ(count, 1) << "at " << q.x << " " << q.y << " " << q.z;
    EXPECT_LT(distance_to_boundary(mesh, q), 1e-12) << "at " << q.x << " " << q.y << " " << q.z;
    ++on_boundary;
  }
  return on_boundary;
}

// Given box A = [0, 2]^3 and box B = [1, 3] x [0.5, 1.5]^2 passing through
// A's face x = 2,
// Then the intersection lines are the square where B's four long faces cross
// that face: y, z in [0.5, 1.5] on x = 2, 4 units long, closed; each piece
// lies on one face of each box. B's end x = 1 lies inside A and crosses
// nothing.
TEST(IntersectionLines, BoxesPassingThroughEachOtherMeetInTheSquareOfTheirCrossing) {
  Polyhedron mesh;
  test::add_box(mesh, {0, 0, 0}, {2, 2, 2});
  test::add_box(mesh, {1, 0.5, 0.5}, {3, 1.5, 1.5});
  const auto pieces = intersection_lines(mesh);
  ASSERT_FALSE(pieces.empty());
  EXPECT_NEAR(total_length(pieces), 4.0, 1e-12);
  EXPECT_EQ(expect_closed_curves(mesh, pieces), 0);
  for (const auto& s : pieces) {
    EXPECT_EQ(s.kind, EdgeKind::intersection);
    EXPECT_LT(s.face0, 6);
    EXPECT_GE(s.face1, 6);
    for (const glm::dvec3& p : {s.a, s.b}) {
      EXPECT_EQ(p.x, 2.0);
      const bool on_square = ((p.y == 0.5 || p.y == 1.5) && p.z >= 0.5 && p.z <= 1.5) ||
                             ((p.z == 0.5 || p.z == 1.5) && p.y >= 0.5 && p.y <= 1.5);
      EXPECT_TRUE(on_square) << p.y << " " << p.z;
    }
  }
}

// Faces that touch without crossing give no lines: boxes standing on a
// floor and on each other, boxes side by side sharing a face's plane, a box
// whose edge lies on another's face, one closed box alone.
TEST(IntersectionLines, FacesThatOnlyTouchGiveNone) {
  Polyhedron mesh;
  test::add_floor(mesh, 4.0);
  test::add_box(mesh, {-1, -1, 0}, {1, 1, 1});          // on the floor
  test::add_box(mesh, {1, -1, 0}, {2, 0, 1});           // beside the first, sharing x = 1
  test::add_box(mesh, {-0.5, -0.5, 1}, {0.5, 0.5, 2});  // on the first
  // Turned 45 degrees about x, resting on its edge on the floor.
  const glm::dmat4 turn =
      glm::rotate(glm::translate(glm::dmat4(1.0), {0, 3, 0}), M_PI / 4, glm::dvec3(1, 0, 0));
  test::add_box(mesh, {-0.5, 0, 0}, {0.5, 1, 1}, turn);
  EXPECT_GT(intersecting_face_pairs(mesh).size(), 0u);  // they do share points
  EXPECT_TRUE(intersection_lines(mesh).empty());
  Polyhedron one;
  test::add_box(one, {0, 0, 0}, {1, 1, 1});
  EXPECT_TRUE(intersection_lines(one).empty());
}

// Given two triangles crossing along y = 0 whose box is wider than the
// largest double (from -1e308 to 1e308 on x and y: the extent, the cell
// count and the plane-side products overflow),
// Then the pair is still found: the screens reject nothing they cannot
// compute, and the exact test decides.
TEST(IntersectionLines, FacesWiderThanTheLargestDoubleAreStillDecidedExactly) {
  Polyhedron mesh;
  auto add = [&](const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    const std::vector<Polyhedron::VertexHandle> v{mesh.add_vertex(meshing::to_openmesh(a)),
                                                  mesh.add_vertex(meshing::to_openmesh(b)),
                                                  mesh.add_vertex(meshing::to_openmesh(c))};
    mesh.add_face(v);
  };
  add({-1e308, -1e308, 0}, {1e308, -1e308, 0}, {0, 1e308, 0});
  add({-0.5e308, 0, -1e308}, {0.5e308, 0, -1e308}, {0, 0, 1e308});
  const auto pairs = intersecting_face_pairs(mesh);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0].a, 0u);
  EXPECT_EQ(pairs[0].b, 1u);
}

// Given two polyhedral spheres of radius 1 (every vertex on the sphere)
// about (0, 0, 0) and (1.2, 0, 0),
// Then the lines lie on both polyhedra: each point between the smallest
// distance of a face's plane from the centre and the radius, from both
// centres; they close up; and their length is that of the smooth spheres'
// circle of radius 0.8 within the facets' error.
TEST(IntersectionLines, TwoSpheresMeetAlongACircle) {
  Polyhedron mesh;
  const glm::dvec3 c0(0.0), c1(1.2, 0.0, 0.0);
  add_sphere(mesh, c0, 1.0, 96);
  const auto half = static_cast<int>(mesh.n_faces());
  add_sphere(mesh, c1, 1.0, 96);
  double inner = 1.0;
  for (auto f : mesh.faces()) {
    std::vector<glm::dvec3> p;
    for (auto v : f.vertices()) p.push_back(meshing::to_glm(mesh.point(v)));
    const glm::dvec3 n = glm::normalize(glm::cross(p[1] - p[0], p[2] - p[0]));
    const glm::dvec3 c = f.idx() < half ? c0 : c1;
    inner = std::min(inner, std::abs(glm::dot(n, p[0] - c)));
  }
  const auto pieces = intersection_lines(mesh);
  ASSERT_GT(pieces.size(), 96u);
  EXPECT_EQ(expect_closed_curves(mesh, pieces), 0);
  for (const auto& s : pieces)
    for (const glm::dvec3& p : {s.a, s.b})
      for (const glm::dvec3& c : {c0, c1}) {
        EXPECT_LE(glm::length(p - c), 1.0 + 1e-12);
        EXPECT_GE(glm::length(p - c), inner - 1e-12);
      }
  EXPECT_NEAR(total_length(pieces), 2.0 * M_PI * 0.8, 2.0 * M_PI * 0.8 * (1.0 - inner) * 2.0);
}

// The teapot's spout and handle pass into its body: its intersection lines
// are curves on the body and the spout or handle that close, or end where
// an open end of the handle (which touches the body at one point) passes
// out of the body.
TEST(IntersectionLines, TeapotSpoutAndHandleMeetTheBodyAlongCurvesThatCloseOrEndAtBoundaries) {
  for (int grid : {8, 13}) {
    SCOPED_TRACE(grid);
    meshing::TessellationOptions options;
    options.grid_u = options.grid_v = grid;
    const Polyhedron mesh = meshing::tessellate(meshing::teapot(), options);
    const auto pieces = intersection_lines(mesh);
    // The exact kernel leaves the rounding mode as it found it.
    EXPECT_EQ(std::fegetround(), FE_TONEAREST);
    ASSERT_GT(pieces.size(), 20u);
    EXPECT_LE(expect_closed_curves(mesh, pieces), 4);
  }
}

}  // namespace
}  // namespace sightline::visibility
