#include "meshing/tessellate_surface.h"

#include <random>
#include <set>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "core/input_error.h"
#include "curves/revolution.h"
#include "meshing/mesh_stats.h"
#include "meshing/plane_equation.h"
#include "meshing/teapot.h"

namespace sightline::meshing {
namespace {

std::vector<glm::dvec3> face_points(const Polyhedron& mesh, OpenMesh::SmartFaceHandle f) {
  std::vector<glm::dvec3> p;
  for (auto v : f.vertices()) p.push_back(to_glm(mesh.point(v)));
  return p;
}

// Every face has area, and its (Newell) normal agrees with the surface
// normals at its vertices: the mesh is oriented the way the surface faces.
void expect_faces_agree_with_surface_normals(const Polyhedron& mesh) {
  int disagreeing = 0;
  for (auto f : mesh.faces()) {
    const auto p = face_points(mesh, f);
    const glm::dvec3 n = newell_plane(p).normal();
    ASSERT_GT(glm::length(n), 0.0);
    for (auto v : f.vertices()) {
      if (glm::dot(glm::normalize(n), to_glm(mesh.normal(v))) < 0.0) ++disagreeing;
    }
  }
  EXPECT_EQ(disagreeing, 0);
}

TEST(Tessellate, TeapotIsManifoldWithItsSixOpenings) {
  const auto patches = teapot();
  for (const double tolerance : {0.0, 0.02}) {
    SCOPED_TRACE(tolerance);
    TessellationOptions options;
    options.tolerance = tolerance;
    TessellationReport report;
    const auto mesh = tessellate(patches, options, &report);
    const auto s = mesh_stats(mesh);
    EXPECT_TRUE(s.manifold);
    // Four pieces: body (rim, body, bottom), lid, handle, spout. The surface
    // is open where Newell left it open: the rim's inner edge and the lid's
    // lower edge (the lid sits in the rim), the spout's tip and base, the
    // handle's two ends (spout and handle pass into the body unjoined).
    EXPECT_EQ(s.components, 4);
    EXPECT_EQ(s.boundary_loops, 6);
    EXPECT_FALSE(s.closed);
    EXPECT_EQ(report.weld.split_faces, 0);
    EXPECT_EQ(report.weld.split_vertices, 1);  // the handle touches the body at (-2, 0, 0.9)
    EXPECT_GT(s.signed_volume, 20.0);          // outward
    expect_faces_agree_with_surface_normals(mesh);
  }
}

TEST(Tessellate, UniformGridCountsAreExact) {
  const auto patches = teapot();
  TessellationOptions options;
  options.grid_u = 4;
  options.grid_v = 6;
  const auto mesh = tessellate(patches, options);
  EXPECT_EQ(mesh.n_faces(), 32u * 4 * 6);  // pole quads become triangles, none vanish
  // Split into triangles, each quad gives two, except the 6 cells around each
  // of the 8 patches that meet the lid's and bottom's poles: those are already
  // triangles, and their second half has no area.
  options.triangles = true;
  EXPECT_EQ(tessellate(patches, options).n_faces(), 2u * 32 * 4 * 6 - 8 * 6);
}

TEST(Tessellate, AdaptiveFacetsAreWithinTheTolerance) {
  const auto patches = teapot();
  const double tolerance = 0.01;
  for (int p : {4, 12, 16, 20}) {  // body, handle, spout, lid
    SCOPED_TRACE(p);
    const auto [nu, nv] = cells_for_tolerance(patches[p], tolerance);
    // The surface at the centre of each cell against the bilinear facet's centre.
    double worst = 0.0;
    for (int i = 0; i < nu; ++i) {
      for (int j = 0; j < nv; ++j) {
        const double u0 = double(i) / nu, u1 = double(i + 1) / nu;
        const double v0 = double(j) / nv, v1 = double(j + 1) / nv;
        for (double a : {0.25, 0.5, 0.75}) {
          for (double b : {0.25, 0.5, 0.75}) {
            const glm::dvec3 bilinear = (1 - a) * (1 - b) * patches[p].evaluate(u0, v0) +
                                        a * (1 - b) * patches[p].evaluate(u1, v0) +
                                        a * b * patches[p].evaluate(u1, v1) +
                                        (1 - a) * b * patches[p].evaluate(u0, v1);
            const glm::dvec3 surface = patches[p].evaluate(u0 + a * (u1 - u0), v0 + b * (v1 - v0));
            worst = std::max(worst, glm::length(bilinear - surface));
          }
        }
      }
    }
    EXPECT_LE(worst, tolerance);
  }
}

TEST(Tessellate, ClosedSurfacesOfRevolutionAreClosedWithEulerCharacteristicTwo) {
  const double s = std::sqrt(0.5);
  const curves::BSplineCurve3 semicircle(
      {{0, 0, -1}, {1, 0, -1}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}},
      curves::KnotVector::nonuniform({0, 0, 0, 1, 1, 2, 2, 2}, 5, 3), {1, s, 1, s, 1});
  const auto sphere = curves::revolve(semicircle, glm::dvec3(0.0), glm::dvec3(0, 0, 1));
  for (const double tolerance : {0.0, 1e-3}) {
    TessellationOptions options;
    options.tolerance = tolerance;
    const auto mesh = tessellate(sphere, options);
    const auto stats = mesh_stats(mesh);
    EXPECT_TRUE(stats.closed);
    EXPECT_TRUE(stats.manifold);
    EXPECT_EQ(stats.euler_characteristic, 2);
    EXPECT_NEAR(stats.signed_volume, 4.0 / 3.0 * M_PI, 0.25);
    EXPECT_GT(stats.signed_volume, 0.0);
    expect_faces_agree_with_surface_normals(mesh);
    for (auto v : mesh.vertices()) EXPECT_NEAR(mesh.point(v).norm(), 1.0, 1e-12);
  }
  // A torus: closed, Euler characteristic 0.
  const curves::BSplineCurve3 circle(
      {{3, 0, 0},
       {3, 0, 1},
       {2, 0, 1},
       {1, 0, 1},
       {1, 0, 0},
       {1, 0, -1},
       {2, 0, -1},
       {3, 0, -1},
       {3, 0, 0}},
      curves::KnotVector::nonuniform({0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4}, 9, 3),
      {1, s, 1, s, 1, s, 1, s, 1});
  const auto torus = tessellate(curves::revolve(circle, glm::dvec3(0.0), glm::dvec3(0, 0, 1)));
  const auto t = mesh_stats(torus);
  EXPECT_TRUE(t.closed);
  EXPECT_EQ(t.euler_characteristic, 0);
  EXPECT_NEAR(t.signed_volume, 2 * M_PI * M_PI * 2 * 1, 2.0);  // 2 pi^2 R r^2
}

}  // namespace
}  // namespace sightline::meshing

namespace sightline::meshing {
namespace {

TEST(Tessellate, AdaptiveBSplineFacetsAreWithinTheToleranceAtCellCentres) {
  // A wavy open B-spline surface: the measured refinement must bring every
  // cell's centre within the tolerance of its facet.
  std::vector<glm::dvec3> points;
  const int n = 8;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) points.push_back({double(i), double(j), ((i + 2 * j) % 3) * 0.7});
  }
  const curves::BSplineSurface surface(curves::KnotVector::open(n, 4),
                                       curves::KnotVector::open(n, 4), points);
  TessellationOptions options;
  options.tolerance = 1e-3;
  options.max_angle = 90;
  TessellationReport report;
  const auto mesh = tessellate(surface, options, &report);
  // At points of each cell other than those the refinement measured (its
  // quarter points), the surface against the cell's bilinear facet.
  double worst = 0.0;
  const auto& us = report.grid_u;
  const auto& vs = report.grid_v;
  ASSERT_GE(us.size(), 2u);
  for (std::size_t i = 0; i + 1 < us.size(); ++i) {
    for (std::size_t j = 0; j + 1 < vs.size(); ++j) {
      for (double a : {0.25, 0.75}) {
        for (double b : {0.25, 0.75}) {
          const glm::dvec3 bilinear = (1 - a) * (1 - b) * surface.evaluate(us[i], vs[j]) +
                                      a * (1 - b) * surface.evaluate(us[i + 1], vs[j]) +
                                      a * b * surface.evaluate(us[i + 1], vs[j + 1]) +
                                      (1 - a) * b * surface.evaluate(us[i], vs[j + 1]);
          const glm::dvec3 p =
              surface.evaluate(us[i] + a * (us[i + 1] - us[i]), vs[j] + b * (vs[j + 1] - vs[j]));
          worst = std::max(worst, glm::length(p - bilinear));
        }
      }
    }
  }
  EXPECT_LE(worst, options.tolerance);
  EXPECT_EQ(mesh.n_faces(), (us.size() - 1) * (vs.size() - 1));
  EXPECT_GT(mesh.n_faces(), 100u);
  EXPECT_TRUE(mesh_stats(mesh).manifold);
  EXPECT_EQ(mesh_stats(mesh).boundary_loops, 1);
}

}  // namespace
}  // namespace sightline::meshing

namespace sightline::meshing {
namespace {

// Every expected segment (ends evaluated on the surface) matches one iso
// edge of the mesh within `tolerance`, and there are no others.
void expect_iso_edges(const Polyhedron& mesh, const EdgeList& edges,
                      const std::vector<std::pair<glm::dvec3, glm::dvec3>>& expected,
                      double tolerance) {
  ASSERT_EQ(edges.size(), expected.size());
  std::vector<char> used(edges.size(), 0);
  for (const auto& [p, q] : expected) {
    bool found = false;
    for (std::size_t k = 0; k < edges.size() && !found; ++k) {
      const glm::dvec3 a = to_glm(mesh.point(Polyhedron::VertexHandle(edges[k][0])));
      const glm::dvec3 b = to_glm(mesh.point(Polyhedron::VertexHandle(edges[k][1])));
      const bool same = (glm::length(a - p) < tolerance && glm::length(b - q) < tolerance) ||
                        (glm::length(a - q) < tolerance && glm::length(b - p) < tolerance);
      if (same && !used[k]) used[k] = 1, found = true;
    }
    EXPECT_TRUE(found) << "no iso edge from " << p.x << "," << p.y << "," << p.z << " to " << q.x
                       << "," << q.y << "," << q.z;
  }
  for (const auto& [a, b] : edges)
    EXPECT_TRUE(
        mesh.find_halfedge(Polyhedron::VertexHandle(a), Polyhedron::VertexHandle(b)).is_valid());
}

// Given a random bicubic patch tessellated on a 6 x 6 grid with 4 x 3
// iso-parameter cells,
// Then the grid becomes 8 x 6 (multiples of the iso cells), and the iso edges
// are exactly the grid's pieces of u = 0, 1/4, ..., 1 and v = 0, 1/3, ..., 1:
// 5 lines of 6 edges and 4 lines of 8, ends on the surface.
TEST(Tessellate, IsoLinesAreTheGridEdgesAlongTheParameterLines) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> r(-0.3, 0.3);
  std::vector<glm::dvec3> points;
  for (int i = 0; i <= 3; ++i)
    for (int j = 0; j <= 3; ++j) points.push_back({i + r(rng), j + r(rng), r(rng)});
  const curves::BezierPatch patch(3, 3, points);
  TessellationOptions options;
  options.grid_u = options.grid_v = 6;
  options.iso_u = 4;
  options.iso_v = 3;
  TessellationReport report;
  const Polyhedron mesh = tessellate(std::span(&patch, 1), options, &report);
  EXPECT_EQ(mesh.n_faces(), 48u);
  std::vector<std::pair<glm::dvec3, glm::dvec3>> expected;
  for (int i = 0; i <= 4; ++i)
    for (int j = 0; j < 6; ++j)
      expected.push_back(
          {patch.evaluate(i / 4.0, j / 6.0), patch.evaluate(i / 4.0, (j + 1) / 6.0)});
  for (int j = 0; j <= 3; ++j)
    for (int i = 0; i < 8; ++i)
      expected.push_back(
          {patch.evaluate(i / 8.0, j / 3.0), patch.evaluate((i + 1) / 8.0, j / 3.0)});
  expect_iso_edges(mesh, report.iso_edges, expected, 1e-12);
}

// Given an open cubic B-spline surface of 8 x 8 points (five knot spans each
// way) on a 3 x 3 grid per span with 2 x 1 iso cells,
// Then each u span gets 4 cells, and the iso lines are the knots and the
// spans' midpoints along u (11 lines of 15 edges) and the knots along v
// (6 lines of 20 edges).
TEST(Tessellate, BSplineIsoLinesDivideEachKnotSpan) {
  std::vector<glm::dvec3> points;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) points.push_back({double(i), double(j), ((i * j) % 3) * 0.4});
  const curves::BSplineSurface surface(curves::KnotVector::open(8, 4),
                                       curves::KnotVector::open(8, 4), points);
  TessellationOptions options;
  options.grid_u = options.grid_v = 3;
  options.iso_u = 2;
  options.iso_v = 1;
  TessellationReport report;
  const Polyhedron mesh = tessellate(surface, options, &report);
  ASSERT_EQ(report.grid_u.size(), 21u);
  ASSERT_EQ(report.grid_v.size(), 16u);
  std::vector<std::pair<glm::dvec3, glm::dvec3>> expected;
  for (int i = 0; i <= 10; ++i)
    for (int j = 0; j < 15; ++j)
      expected.push_back(
          {surface.evaluate(i / 2.0, j / 3.0), surface.evaluate(i / 2.0, (j + 1) / 3.0)});
  for (int j = 0; j <= 5; ++j)
    for (int i = 0; i < 20; ++i)
      expected.push_back({surface.evaluate(i / 4.0, j), surface.evaluate((i + 1) / 4.0, j)});
  expect_iso_edges(mesh, report.iso_edges, expected, 1e-12);
}

// The teapot tessellated adaptively with iso lines: every iso edge is an
// edge of the mesh, each once, and every patch's cells are multiples of the
// iso cells (so the lines of every patch are there: at least 3 x 2 of them
// per patch, fewer only where a side collapses to a pole).
TEST(Tessellate, AdaptiveTeapotIsoLinesAreMeshEdges) {
  TessellationOptions options;
  options.tolerance = 0.01;
  options.iso_u = 3;
  options.iso_v = 2;
  TessellationReport report;
  const Polyhedron mesh = tessellate(teapot(), options, &report);
  std::set<int> edges;
  for (const auto& [a, b] : report.iso_edges) {
    const auto h = mesh.find_halfedge(Polyhedron::VertexHandle(a), Polyhedron::VertexHandle(b));
    ASSERT_TRUE(h.is_valid());
    EXPECT_TRUE(edges.insert(mesh.edge_handle(h).idx()).second);
  }
  EXPECT_GT(edges.size(), 32u * 5u * 4u);
  EXPECT_LT(edges.size(), mesh.n_edges());
  // Out of range.
  options.iso_u = kMaxIsoCells + 1;
  EXPECT_THROW(tessellate(teapot(), options), core::InputError);
}

}  // namespace
}  // namespace sightline::meshing

namespace sightline::meshing {
namespace {

// Given a bicubic patch seen in perspective (a 60-degree view 800 pixels
// high) at two distances, tessellated to 0.25 pixels in the image,
// Then every facet's error, measured in the image at points the refinement
// never sampled, is within 0.25 pixels, and the far patch gets fewer cells.
TEST(Tessellate, ImageToleranceHoldsInPixelsAndCoarsensWithDistance) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> r(-0.4, 0.4);
  std::vector<glm::dvec3> points;
  for (int i = 0; i <= 3; ++i)
    for (int j = 0; j <= 3; ++j) points.push_back({i - 1.5 + r(rng), j - 1.5 + r(rng), r(rng)});
  const curves::BezierPatch patch(3, 3, points);
  const double height = 800.0, fov = 60.0;
  const glm::dvec3 eye(0, 0, 6), forward(0, 0, -1);
  // The image of a point: pixels from the centre (x right, y up).
  auto image = [&](const glm::dvec3& p) {
    const double d = glm::dot(p - eye, forward);
    const double focal = 0.5 * height / std::tan(0.5 * glm::radians(fov));
    return glm::dvec2(p.x - eye.x, p.y - eye.y) * focal / d;
  };
  int near_cells = 0;
  for (double shift : {0.0, -30.0}) {
    SCOPED_TRACE(shift);
    TessellationOptions options;
    options.image.pixels = 0.25;
    options.image.eye = eye;
    options.image.forward = forward;
    options.image.pixel_per_depth = 2.0 * std::tan(0.5 * glm::radians(fov)) / height;
    options.image.to_world = glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, shift));
    TessellationReport report;
    tessellate(std::span(&patch, 1), options, &report);
    ASSERT_EQ(report.cells.size(), 1u);
    const auto [nu, nv] = report.cells[0];
    auto world = [&](double u, double v) {
      return glm::dvec3(options.image.to_world * glm::dvec4(patch.evaluate(u, v), 1.0));
    };
    double worst = 0.0;
    for (int i = 0; i < nu; ++i)
      for (int j = 0; j < nv; ++j) {
        const double u0 = double(i) / nu, u1 = double(i + 1) / nu;
        const double v0 = double(j) / nv, v1 = double(j + 1) / nv;
        for (double a : {0.3, 0.5, 0.7})
          for (double b : {0.3, 0.5, 0.7}) {
            const glm::dvec3 facet = (1 - a) * (1 - b) * world(u0, v0) +
                                     a * (1 - b) * world(u1, v0) + a * b * world(u1, v1) +
                                     (1 - a) * b * world(u0, v1);
            const glm::dvec3 surface = world(u0 + a * (u1 - u0), v0 + b * (v1 - v0));
            worst = std::max(worst, glm::length(image(surface) - image(facet)));
          }
      }
    EXPECT_LE(worst, 0.25);
    if (shift == 0.0)
      near_cells = nu * nv;
    else
      EXPECT_LT(4 * nu * nv, near_cells);
  }
}

}  // namespace
}  // namespace sightline::meshing
