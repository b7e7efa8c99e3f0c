#include "visibility/contour_lines.h"

#include <cmath>
#include <map>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "core/input_error.h"
#include "meshing/heightfield.h"
#include "tests/support/scenes.h"

namespace sightline::visibility {
namespace {

using meshing::Polyhedron;

std::vector<WorldSegment> all_contours(const Polyhedron& mesh, double interval, double base = 0.0) {
  return contour_lines(mesh, 0, static_cast<std::uint32_t>(mesh.n_faces()), {interval, base});
}

// A heightfield of z = f(x, y) over [-1, 1]^2 on n x n samples.
template <class F>
Polyhedron surface(int n, F f) {
  meshing::Raster heights(n, n, 1);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = -1.0 + 2.0 * i / (n - 1), y = 1.0 - 2.0 * j / (n - 1);
      heights.values[std::size_t(j) * n + i] = float(f(x, y));
    }
  return meshing::heightfield_mesh(heights);
}

TEST(ContourLines, EveryPieceLiesOnItsLevelAndItsFace) {
  const Polyhedron mesh = surface(33, [](double x, double y) { return x * x + 0.5 * y * y; });
  const auto pieces = all_contours(mesh, 0.1, 0.05);
  ASSERT_GT(pieces.size(), 100u);
  for (const auto& s : pieces) {
    EXPECT_EQ(s.kind, EdgeKind::contour);
    EXPECT_GE(s.face0, 0);
    EXPECT_EQ(s.face1, -1);
    EXPECT_EQ(s.a.z, s.b.z);
    const double k = (s.a.z - 0.05) / 0.1;
    EXPECT_NEAR(k, std::round(k), 1e-9);
  }
}

TEST(ContourLines, LevelsOfAParaboloidAreClosedLoops) {
  // Every end point is shared by exactly two pieces (bit for bit): the
  // levels of the bowl z = x^2 + y^2 below its rim are closed curves.
  const Polyhedron mesh = surface(41, [](double x, double y) { return x * x + y * y; });
  const auto pieces = all_contours(mesh, 0.2, 0.1);  // 0.1, 0.3, ..., 0.9: inside the rim
  std::map<std::pair<double, double>, int> uses;
  for (const auto& s : pieces) {
    if (s.a.z > 0.95) continue;
    ++uses[{s.a.x, s.a.y}];
    ++uses[{s.b.x, s.b.y}];
    // Near the circle of radius sqrt(level): within the grid's chordal error.
    for (const auto& p : {s.a, s.b}) EXPECT_NEAR(std::hypot(p.x, p.y), std::sqrt(p.z), 0.01);
  }
  ASSERT_FALSE(uses.empty());
  for (const auto& [point, count] : uses) EXPECT_EQ(count, 2) << point.first << "," << point.second;
}

TEST(ContourLines, ALevelAlongAnEdgeGivesOneLine) {
  // Two triangles sharing the edge (0,0,0)-(1,0,0) at level 0, one rising
  // from it and one falling: the edge is drawn once, by the lower face.
  Polyhedron mesh;
  const auto v0 = mesh.add_vertex({0, 0, 0}), v1 = mesh.add_vertex({1, 0, 0});
  const auto up = mesh.add_vertex({0.5, 1, 1}), down = mesh.add_vertex({0.5, -1, -1});
  mesh.add_face(v0, v1, up);
  mesh.add_face(v1, v0, down);
  const auto pieces = all_contours(mesh, 1.0);
  ASSERT_EQ(pieces.size(), 1u);  // the levels -1 and 1 touch single corners only
  const auto& s = pieces[0];
  EXPECT_EQ(s.face0, 1);
  EXPECT_EQ(std::min(s.a.x, s.b.x), 0.0);
  EXPECT_EQ(std::max(s.a.x, s.b.x), 1.0);
  EXPECT_EQ(s.a.y, 0.0);
  EXPECT_EQ(s.b.y, 0.0);
}

TEST(ContourLines, ALevelThroughAVertexGivesOneLineThroughIt) {
  // A saddle z = x y around a centre vertex at level 0, its eight neighbours
  // on a square: the level is the two axes, four pieces meeting at the centre,
  // one from each face that has corners below it.
  Polyhedron mesh;
  const auto c = mesh.add_vertex({0, 0, 0});
  std::vector<Polyhedron::VertexHandle> ring;
  const double xs[] = {1, 1, 0, -1, -1, -1, 0, 1}, ys[] = {0, 1, 1, 1, 0, -1, -1, -1};
  for (int i = 0; i < 8; ++i) ring.push_back(mesh.add_vertex({xs[i], ys[i], xs[i] * ys[i]}));
  for (int i = 0; i < 8; ++i) mesh.add_face(c, ring[i], ring[(i + 1) % 8]);
  int at_centre = 0;
  for (const auto& s : all_contours(mesh, 1.0, 0.0)) {
    if (s.a.z != 0.0) continue;
    for (const auto& p : {s.a, s.b}) at_centre += p == glm::dvec3(0.0);
    EXPECT_TRUE(s.a.x * s.a.y == 0.0 && s.b.x * s.b.y == 0.0);  // along an axis
  }
  EXPECT_EQ(at_centre, 4);
}

TEST(ContourLines, RefusesABadIntervalAndTooManyLevels) {
  const Polyhedron mesh = surface(5, [](double x, double) { return x; });
  EXPECT_THROW(all_contours(mesh, 0.0), core::InputError);
  EXPECT_THROW(all_contours(mesh, std::nan("")), core::InputError);
  EXPECT_THROW(all_contours(mesh, 1.0, INFINITY), core::InputError);
  EXPECT_THROW(all_contours(mesh, 1e-9), core::InputError);
  EXPECT_NO_THROW(all_contours(mesh, 1e-4));
  // 1e5 levels are allowed, but across 20,000 triangles they would make 2e7 pieces.
  const Polyhedron fine = surface(101, [](double x, double) { return x; });
  try {
    all_contours(fine, 2.00001e-5);
    ADD_FAILURE() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pieces are drawn"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sightline::visibility
