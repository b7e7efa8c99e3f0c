// Self-similar generators against their closed forms: counts per level, the
// Koch curve's length (4/3)^n, the gasket's area (3/4)^n, the snowflake's area,
// the tetrahedron's volume (1/2)^n, box-counting dimensions, and the
// invariants of the meshes (closed, outward, Euler characteristic).
#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include <gtest/gtest.h>

#include "core/input_error.h"
#include "fractals/fractal_tree.h"
#include "fractals/ifs.h"
#include "fractals/koch.h"
#include "fractals/sierpinski.h"
#include "meshing/mesh_stats.h"

namespace sightline::fractals {
namespace {

double signed_area(const std::vector<glm::dvec2>& polygon) {
  double area = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const glm::dvec2 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
    area += a.x * b.y - a.y * b.x;
  }
  return 0.5 * area;
}

// Signed volume of each connected component (divergence theorem over its faces).
std::vector<double> component_volumes(const meshing::Polyhedron& mesh) {
  const auto component = meshing::face_components(mesh);
  std::vector<double> volume;
  for (auto f : mesh.faces()) {
    const std::size_t c = std::size_t(component[f.idx()]);
    if (volume.size() <= c) volume.resize(c + 1, 0.0);
    std::vector<glm::dvec3> p;
    for (auto v : f.vertices()) p.push_back(meshing::to_glm(mesh.point(v)));
    for (std::size_t k = 1; k + 1 < p.size(); ++k)
      volume[c] += glm::dot(p[0], glm::cross(p[k], p[k + 1])) / 6.0;
  }
  return volume;
}

// The box-counting dimension of a point set in [0, 1]^2: the slope of log N(s)
// against log(1/s) over boxes of side 2^-lo .. 2^-hi.
double box_dimension(const std::vector<glm::dvec2>& points, int lo, int hi) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (int level = lo; level <= hi; ++level) {
    const double cells = std::ldexp(1.0, level);
    std::set<std::pair<long, long>> boxes;
    for (const auto& p : points)
      boxes.insert(
          {long(std::floor(p.x * cells * 0.9999999)), long(std::floor(p.y * cells * 0.9999999))});
    const double x = level * std::log(2.0), y = std::log(double(boxes.size()));
    sx += x, sy += y, sxx += x * x, sxy += x * y, ++n;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

TEST(SierpinskiGasket, HasThreeToTheDepthTrianglesAndAreaThreeQuartersPerLevel) {
  const double area0 = std::sqrt(3.0) / 4.0;
  for (int depth = 0; depth <= 7; ++depth) {
    SCOPED_TRACE(depth);
    const auto triangles = sierpinski_gasket(depth);
    ASSERT_EQ(triangles.size(), std::size_t(std::pow(3, depth)));
    double area = 0.0;
    for (const auto& t : triangles) {
      const double a = signed_area({t[0], t[1], t[2]});
      EXPECT_GT(a, 0.0);  // counter-clockwise
      area += a;
    }
    EXPECT_NEAR(area, area0 * std::pow(0.75, depth), 1e-13);
  }
}

TEST(SierpinskiGasket, BoxCountingDimensionIsLog3OverLog2) {
  // Corners of the depth-9 gasket triangles (the IFS attractor's sample).
  std::vector<glm::dvec2> points;
  for (const auto& t : sierpinski_gasket(9))
    for (const auto& p : t) points.push_back(p);
  EXPECT_NEAR(box_dimension(points, 2, 7), std::log(3.0) / std::log(2.0), 0.04);
}

TEST(SierpinskiGasket, IfsDeterministicPointsAreCornersOfTheGasket) {
  // Two generators of one set: the IFS images of the corner (0, 0) after n
  // levels are exactly the first corners of the depth-n gasket triangles.
  for (int depth : {1, 3, 6}) {
    SCOPED_TRACE(depth);
    std::set<std::pair<double, double>> corners;
    for (const auto& t : sierpinski_gasket(depth)) corners.insert({t[0].x, t[0].y});
    const auto points = ifs_deterministic(sierpinski_ifs(), depth);
    ASSERT_EQ(points.size(), corners.size());
    for (const auto& p : points) {
      auto it = corners.lower_bound({p.x - 1e-12, -1e300});
      bool found = false;
      for (; it != corners.end() && it->first <= p.x + 1e-12; ++it)
        found = found || std::abs(it->second - p.y) < 1e-12;
      EXPECT_TRUE(found) << p.x << "," << p.y;
    }
  }
}

TEST(SierpinskiGasket, MeshHasOneFlatComponentPerTriangle) {
  const auto mesh = sierpinski_gasket_mesh(4);
  const auto stats = meshing::mesh_stats(mesh);
  EXPECT_EQ(mesh.n_faces(), 81u);
  EXPECT_EQ(stats.components, 81);
  for (auto f : mesh.faces()) EXPECT_NEAR(mesh.normal(f)[2], 1.0, 1e-12);
}

TEST(SierpinskiTetrahedron, HasFourToTheDepthClosedOutwardTetrahedraHalvingTheVolume) {
  const double volume0 = 1.0 / (6.0 * std::sqrt(2.0));  // regular, edge 1
  for (int depth = 0; depth <= 4; ++depth) {
    SCOPED_TRACE(depth);
    const auto mesh = sierpinski_tetrahedron(depth);
    const auto stats = meshing::mesh_stats(mesh);
    const int count = 1 << (2 * depth);
    EXPECT_EQ(stats.components, count);
    EXPECT_TRUE(stats.closed);
    EXPECT_TRUE(stats.manifold);
    EXPECT_EQ(stats.euler_characteristic, 2 * count);
    double total = 0.0;
    for (double v : component_volumes(mesh)) {
      EXPECT_NEAR(v, volume0 / std::pow(8.0, depth), 1e-15);  // positive: outward
      total += v;
    }
    EXPECT_NEAR(total, volume0 * std::pow(0.5, depth), 1e-13);
  }
}

TEST(KochCurve, LengthGrowsByFourThirdsPerLevel) {
  for (int depth = 0; depth <= 8; ++depth) {
    SCOPED_TRACE(depth);
    const auto line = koch_curve(depth);
    ASSERT_EQ(line.size(), std::size_t(std::pow(4, depth)) + 1);
    double length = 0.0;
    for (std::size_t i = 0; i + 1 < line.size(); ++i) length += glm::distance(line[i], line[i + 1]);
    EXPECT_NEAR(length, std::pow(4.0 / 3.0, depth), 1e-11);
    EXPECT_EQ(line.front(), glm::dvec2(0, 0));
    EXPECT_NEAR(glm::distance(line.back(), glm::dvec2(1, 0)), 0.0, 1e-15);
  }
}

TEST(KochCurve, BoxCountingDimensionIsLog4OverLog3) {
  // Points along the depth-8 curve, every segment sampled.
  std::vector<glm::dvec2> points;
  const auto line = koch_curve(8);
  for (std::size_t i = 0; i + 1 < line.size(); ++i)
    for (int k = 0; k < 4; ++k) points.push_back(line[i] + (line[i + 1] - line[i]) * (k / 4.0));
  // Box counting in base 3 is exact for Koch; base 2 is close.
  EXPECT_NEAR(box_dimension(points, 3, 9), std::log(4.0) / std::log(3.0), 0.06);
}

TEST(KochSnowflake, IsACounterClockwisePolygonWithTheClosedFormArea) {
  const double area0 = std::sqrt(3.0) / 4.0;
  for (int depth = 0; depth <= 6; ++depth) {
    SCOPED_TRACE(depth);
    const auto polygon = koch_snowflake(depth);
    ASSERT_EQ(polygon.size(), 3 * std::size_t(std::pow(4, depth)));
    EXPECT_NEAR(signed_area(polygon), area0 * (1.6 - 0.6 * std::pow(4.0 / 9.0, depth)), 1e-12);
  }
}

TEST(FractalTree, IsOneClosedOutwardPrismPerBranch) {
  TreeOptions options;
  options.depth = 4;
  options.branches = 3;
  const auto mesh = fractal_tree(options);
  const auto stats = meshing::mesh_stats(mesh);
  const int branches = 1 + 3 + 9 + 27 + 81;
  EXPECT_EQ(tree_branch_count(options), branches);
  EXPECT_EQ(stats.components, branches);
  EXPECT_TRUE(stats.closed);
  EXPECT_TRUE(stats.manifold);
  EXPECT_EQ(stats.euler_characteristic, 2 * branches);
  EXPECT_EQ(mesh.n_faces(), std::size_t(branches * (options.sides + 2)));
  // Each frustum's volume: h pi-free polygon formula (h/3)(A1 + A2 + sqrt(A1 A2)).
  const auto volumes = component_volumes(mesh);
  double length = options.trunk_length, radius = options.trunk_radius;
  const double polygon = 0.5 * options.sides * std::sin(2.0 * std::numbers::pi / options.sides);
  int index = 0;
  for (int level = 0, count = 1; level <= options.depth; ++level, count *= 3) {
    const double a1 = polygon * radius * radius;
    const double a2 = a1 * options.radius_ratio * options.radius_ratio;
    const double expected = length / 3.0 * (a1 + a2 + std::sqrt(a1 * a2));
    for (int k = 0; k < count; ++k, ++index) EXPECT_NEAR(volumes[index], expected, 1e-12 * 1e3);
    length *= options.length_ratio;
    radius *= options.radius_ratio;
  }
}

TEST(FractalTree, RefusesTooManyBranchesNamingTheCount) {
  TreeOptions options;
  options.depth = 20;
  try {
    fractal_tree(options);
    FAIL();
  } catch (const core::InputError& error) {
    EXPECT_NE(std::string(error.what()).find("the limit is 4000000"), std::string::npos)
        << error.what();
  }
}

TEST(Ifs, ChaosGameVisitsEachMapWithItsProbability) {
  // Every point is the image of the one before under exactly one map: count which.
  const Ifs fern = barnsley_fern();
  const auto points = ifs_random(fern, 200000, 7);
  std::vector<int> uses(fern.maps.size(), 0);
  for (std::size_t k = 1; k < points.size(); ++k) {
    int match = -1;
    for (std::size_t m = 0; m < fern.maps.size(); ++m)
      if (glm::distance(fern.maps[m](points[k - 1]), points[k]) < 1e-12) match = int(m);
    ASSERT_GE(match, 0);
    ++uses[match];
  }
  for (std::size_t m = 0; m < fern.maps.size(); ++m)
    EXPECT_NEAR(uses[m] / double(points.size() - 1), fern.maps[m].probability, 0.005);
  const auto [lo, hi] = bounding_box(points);
  EXPECT_GT(lo.x, -2.2);
  EXPECT_LT(hi.x, 2.7);
  EXPECT_GE(lo.y, 0.0);
  EXPECT_LT(hi.y, 10.0);
  EXPECT_EQ(ifs_random(fern, 1000, 7),
            std::vector<glm::dvec2>(points.begin(), points.begin() + 1000));
}

TEST(Ifs, RefusesMapsThatDoNotContract) {
  Ifs ifs{{{1.1, 0, 0, 0.5, 0, 0, 1.0}}};
  EXPECT_THROW(check_ifs(ifs), core::InputError);
  ifs.maps[0].a = 0.5;
  ifs.maps[0].probability = -1.0;
  EXPECT_THROW(check_ifs(ifs), core::InputError);
  EXPECT_THROW(check_ifs(Ifs{}), core::InputError);
  EXPECT_EQ(ifs_deterministic(sierpinski_ifs(), 5).size(), 243u);
  EXPECT_THROW(ifs_deterministic(sierpinski_ifs(), 30), core::InputError);
}

}  // namespace
}  // namespace sightline::fractals
