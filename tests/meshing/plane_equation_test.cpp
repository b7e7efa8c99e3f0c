#include "meshing/plane_equation.h"

#include <random>

#include <gtest/gtest.h>

#include "meshing/polygon_tables.h"

namespace sightline::meshing {
namespace {

double det3(double a, double b, double c, double d, double e, double f, double g, double h,
            double i) {
  return a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
}

TEST(PlaneEquation, NewellAgreesWithTheDeterminantFormOnTriangles) {
  // The classic determinants: A = |1 y z|, B = |x 1 z|, C = |x y 1|, D = -|x y z|.
  std::mt19937_64 rng(91);
  std::uniform_real_distribution<double> coordinate(-5, 5);
  for (int trial = 0; trial < 200; ++trial) {
    glm::dvec3 p[3];
    for (auto& q : p) q = {coordinate(rng), coordinate(rng), coordinate(rng)};
    const double a = det3(1, p[0].y, p[0].z, 1, p[1].y, p[1].z, 1, p[2].y, p[2].z);
    const double b = det3(p[0].x, 1, p[0].z, p[1].x, 1, p[1].z, p[2].x, 1, p[2].z);
    const double c = det3(p[0].x, p[0].y, 1, p[1].x, p[1].y, 1, p[2].x, p[2].y, 1);
    const double d = -det3(p[0].x, p[0].y, p[0].z, p[1].x, p[1].y, p[1].z, p[2].x, p[2].y, p[2].z);
    const Plane plane = newell_plane(p);
    const double scale = std::max({1.0, std::abs(a), std::abs(b), std::abs(c), std::abs(d)});
    EXPECT_NEAR(plane.a, a, 1e-10 * scale);
    EXPECT_NEAR(plane.b, b, 1e-10 * scale);
    EXPECT_NEAR(plane.c, c, 1e-10 * scale);
    EXPECT_NEAR(plane.d, d, 1e-10 * scale);
  }
}

TEST(PlaneEquation, ClassifiesPointsOnBothSidesAndOnThePlane) {
  const glm::dvec3 square[4] = {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};  // z = 1, normal +z
  const Plane plane = newell_plane(square);
  EXPECT_EQ(plane.normal(), glm::dvec3(0, 0, 2));  // twice the area
  EXPECT_EQ(plane.d, -2.0);
  EXPECT_EQ(classify(plane, {0.5, 0.5, 2.0}), Side::outside);
  EXPECT_EQ(classify(plane, {0.5, 0.5, 0.0}), Side::inside);
  EXPECT_EQ(classify(plane, {7.0, -3.0, 1.0}), Side::on);
  EXPECT_EQ(classify(plane, {0.0, 0.0, 1.0 + 1e-12}), Side::on);
  EXPECT_EQ(classify(plane, {0.0, 0.0, 1.0 + 1e-6}, 1e-9), Side::outside);
}

TEST(PlaneEquation, NewellIsRobustForANonPlanarQuad) {
  // A slightly twisted quad: the plane is the least-squares-like average.
  const glm::dvec3 quad[4] = {{0, 0, 0}, {1, 0, 0.01}, {1, 1, 0}, {0, 1, 0.01}};
  const Plane plane = newell_plane(quad);
  EXPECT_GT(plane.c, 0.0);
  EXPECT_NEAR(plane.c / glm::length(plane.normal()), 1.0, 1e-3);
}

TEST(PolygonTables, CubeHasEightVerticesTwelveEdgesSixSquares) {
  Polyhedron cube;
  std::vector<Polyhedron::VertexHandle> v;
  for (int i = 0; i < 8; ++i)
    v.push_back(cube.add_vertex({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)}));
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) cube.add_face({v[f[0]], v[f[1]], v[f[2]], v[f[3]]});
  const auto t = polygon_tables(cube);
  EXPECT_EQ(t.vertices.size(), 8u);
  EXPECT_EQ(t.edges.size(), 12u);
  ASSERT_EQ(t.polygons.size(), 6u);
  for (std::size_t s = 0; s < 6; ++s) {
    ASSERT_EQ(t.polygons[s].size(), 4u);
    // Consecutive edges of a polygon share a vertex.
    for (int k = 0; k < 4; ++k) {
      const auto& e1 = t.edges[t.polygons[s][k]];
      const auto& e2 = t.edges[t.polygons[s][(k + 1) % 4]];
      EXPECT_TRUE(e1[0] == e2[0] || e1[0] == e2[1] || e1[1] == e2[0] || e1[1] == e2[1]);
    }
    // Outward planes: the cube's centre is inside every one.
    EXPECT_EQ(classify(t.planes[s], {0.5, 0.5, 0.5}), Side::inside);
  }
  const std::string text = format_tables(t);
  EXPECT_NE(text.find("E11 V"), std::string::npos);
  EXPECT_NE(text.find("S5 E"), std::string::npos);
}

}  // namespace
}  // namespace sightline::meshing

#include "meshing/triangulate_polygon.h"

namespace sightline::meshing {
namespace {

double area2(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  return glm::cross(b - a, c - a).z;
}

TEST(TriangulatePolygon, EarClippingCoversAConcavePolygonExactly) {
  // An L listed from a vertex whose fan would cover the notch.
  const std::vector<glm::dvec3> l = {{2, 1, 0}, {1, 1, 0}, {1, 2, 0},
                                     {0, 2, 0}, {0, 0, 0}, {2, 0, 0}};
  std::vector<std::array<int, 3>> triangles;
  triangulate_polygon(l, triangles);
  ASSERT_EQ(triangles.size(), 4u);
  double total = 0.0;
  for (const auto& t : triangles) {
    const double a = area2(l[t[0]], l[t[1]], l[t[2]]);
    EXPECT_GT(a, 0.0);  // counter-clockwise, like the polygon
    total += a;
    // No triangle reaches into the notch (1, 2) x (1, 2).
    const glm::dvec3 c = (l[t[0]] + l[t[1]] + l[t[2]]) / 3.0;
    EXPECT_FALSE(c.x > 1.0 && c.y > 1.0);
  }
  EXPECT_DOUBLE_EQ(total, 2.0 * 3.0);
}

TEST(TriangulatePolygon, ConvexPolygonsAreFannedFromTheirFirstVertex) {
  const std::vector<glm::dvec3> quad = {{0, 0, 0}, {1, 0, 0.2}, {1, 1, 0}, {0, 1, 0.1}};
  std::vector<std::array<int, 3>> triangles;
  triangulate_polygon(quad, triangles);
  ASSERT_EQ(triangles.size(), 2u);
  EXPECT_EQ(triangles[0], (std::array<int, 3>{0, 1, 2}));
  EXPECT_EQ(triangles[1], (std::array<int, 3>{0, 2, 3}));
}

}  // namespace
}  // namespace sightline::meshing
