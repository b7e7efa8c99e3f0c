#include "meshing/weld.h"

#include <random>
#include <sstream>

#include <gtest/gtest.h>
#include <OpenMesh/Tools/Utils/MeshCheckerT.hh>

#include "meshing/teapot.h"
#include "meshing/tessellate_surface.h"

namespace sightline::meshing {
namespace {

// OpenMesh's own consistency check of every vertex, halfedge and face.
void expect_consistent(const Polyhedron& mesh) {
  std::ostringstream problems;
  OpenMesh::Utils::MeshCheckerT<Polyhedron> checker(mesh);
  EXPECT_TRUE(checker.check(OpenMesh::Utils::MeshCheckerT<Polyhedron>::CHECK_ALL, problems))
      << problems.str();
}

// The mesh rebuilt by OpenMesh's add_face from its faces' vertex lists: the
// peer that weld's direct halfedge construction must agree with.
Polyhedron rebuilt_by_add_face(const Polyhedron& mesh) {
  Polyhedron out;
  for (auto v : mesh.vertices()) out.add_vertex(mesh.point(v));
  for (auto f : mesh.faces()) {
    std::vector<Polyhedron::VertexHandle> vs;
    for (auto v : f.vertices()) vs.push_back(Polyhedron::VertexHandle(v.idx()));
    EXPECT_TRUE(out.add_face(vs).is_valid());
  }
  return out;
}

// Same faces (vertex cycles from the same first vertex), same edges in the
// same order and direction, same next, previous and face of every halfedge,
// same boundary vertices with the same halfedge out of each.
void expect_same_structure(const Polyhedron& a, const Polyhedron& b) {
  ASSERT_EQ(a.n_vertices(), b.n_vertices());
  ASSERT_EQ(a.n_edges(), b.n_edges());
  ASSERT_EQ(a.n_faces(), b.n_faces());
  for (auto h : a.halfedges()) {
    const auto g = b.halfedge_handle(h.idx());
    ASSERT_EQ(a.from_vertex_handle(h).idx(), b.from_vertex_handle(g).idx()) << h.idx();
    ASSERT_EQ(a.to_vertex_handle(h).idx(), b.to_vertex_handle(g).idx()) << h.idx();
    ASSERT_EQ(a.face_handle(h).idx(), b.face_handle(g).idx()) << h.idx();
    ASSERT_EQ(a.next_halfedge_handle(h).idx(), b.next_halfedge_handle(g).idx()) << h.idx();
    ASSERT_EQ(a.prev_halfedge_handle(h).idx(), b.prev_halfedge_handle(g).idx()) << h.idx();
  }
  for (auto f : a.faces()) {
    std::vector<int> va, vb;
    for (auto v : f.vertices()) va.push_back(v.idx());
    for (auto v : b.fv_range(b.face_handle(f.idx()))) vb.push_back(v.idx());
    ASSERT_EQ(va, vb) << f.idx();
  }
  for (auto v : a.vertices()) {
    const auto w = b.vertex_handle(v.idx());
    ASSERT_EQ(a.is_boundary(v), b.is_boundary(w)) << v.idx();
    ASSERT_EQ(a.valence(v), b.valence(w)) << v.idx();
    if (a.is_boundary(v)) {
      ASSERT_EQ(a.halfedge_handle(v).idx(), b.halfedge_handle(w).idx()) << v.idx();
    }
  }
}

// An n x n grid of cells over [0, n]^2 (quads, or two triangles, at random),
// with a share of the cells left out: holes, islands, and vertices where two
// fans of cells meet only at a corner.
FaceSoup holey_grid(int n, double holes, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  FaceSoup soup;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) soup.points.push_back({i, j, 0.1 * u(rng)});
  auto at = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      if (u(rng) < holes) continue;
      const int a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      if (u(rng) < 0.5) {
        soup.faces.add({a, b, c, d});
      } else {
        soup.faces.add({a, b, c});
        soup.faces.add({a, c, d});
      }
    }
  }
  return soup;
}

WeldOptions as_a_file() {
  WeldOptions options;
  options.merge = false;
  options.orient = false;
  return options;
}

TEST(Weld, HalfedgesWrittenDirectlyAgreeWithOpenMeshAddFace) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    SCOPED_TRACE(seed);
    WeldReport report;
    const Polyhedron mesh = weld(holey_grid(12, 0.05 * (seed % 8), seed), as_a_file(), &report);
    EXPECT_EQ(report.split_faces, 0);
    expect_consistent(mesh);
    expect_same_structure(mesh, rebuilt_by_add_face(mesh));
  }
}

TEST(Weld, TwoFansMeetingAtAVertexBecomeTwoVertices) {
  // Two triangles touching only at the point 0: a bowtie.
  FaceSoup soup;
  soup.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}};
  soup.faces.add({0, 1, 2});
  soup.faces.add({0, 3, 4});
  WeldReport report;
  const Polyhedron mesh = weld(soup, as_a_file(), &report);
  EXPECT_EQ(report.split_vertices, 1);
  EXPECT_EQ(mesh.n_vertices(), 6u);
  expect_consistent(mesh);
  for (auto v : mesh.vertices()) EXPECT_TRUE(mesh.is_boundary(v));
}

// Given a flat bowtie (two triangles meeting at a point, which becomes two
// vertices) as a soup without normals, and with a normal at some points and a
// zero one at the others,
// Then without normals every vertex takes the faces' (0, 0, 1); with them,
// the vertices whose point has none have the zero normal exactly (unset:
// shading takes the faces' around them), never what OpenMesh left in the
// memory, and the others their unit normal.
TEST(Weld, VerticesWithoutANormalHaveTheZeroNormal) {
  FaceSoup soup;
  soup.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}};
  soup.faces.add({0, 1, 2});
  soup.faces.add({0, 3, 4});
  const Polyhedron bare = weld(soup, as_a_file());
  for (auto v : bare.vertices()) EXPECT_EQ(bare.normal(v), OpenMesh::Vec3d(0, 0, 1));
  soup.normals = {{0, 0, 2}, {0, 0, 0}, {0, 0, 1}, {0, 0, 0}, {0, 0, 3}};
  for (const bool file : {true, false}) {
    const Polyhedron mesh = weld(soup, file ? as_a_file() : WeldOptions{});
    int unset = 0;
    for (auto v : mesh.vertices()) {
      const OpenMesh::Vec3d n = mesh.normal(v);
      if (n == kNoNormal)
        ++unset;
      else
        EXPECT_EQ(n, OpenMesh::Vec3d(0, 0, 1));
    }
    EXPECT_EQ(unset, 2);
  }
}

TEST(Weld, ClosedAndTessellatedMeshesAgreeWithAddFace) {
  // The tessellated teapot (merged, oriented, its handle split off the body)
  // and a closed cube of quads.
  const Polyhedron pot = tessellate(teapot());
  expect_consistent(pot);
  expect_same_structure(pot, rebuilt_by_add_face(pot));
  FaceSoup cube;
  for (int k = 0; k < 8; ++k) cube.points.push_back({k & 1, (k >> 1) & 1, (k >> 2) & 1});
  for (const auto& q : std::vector<std::vector<int>>{
           {0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}})
    cube.faces.add(q);
  const Polyhedron box = weld(cube, as_a_file());
  EXPECT_EQ(box.n_edges(), 12u);
  for (auto v : box.vertices()) EXPECT_FALSE(box.is_boundary(v));
  expect_consistent(box);
  expect_same_structure(box, rebuilt_by_add_face(box));
}

TEST(Weld, AnEdgeOfThreeFacesOrTwoRunningOneWayGivesFacesTheirOwnVertices) {
  // Three triangles on the edge 0-1 (a fin): no two share a fan at 0 or 1, so
  // each gets its own copies of both. Then two triangles that run the edge
  // 0-1 the same way: one fan at each end, and the second face is refused by
  // add_face and given vertices of its own.
  FaceSoup fin;
  fin.points = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}, {0.5, 0, 1}};
  fin.faces.add({0, 1, 2});
  fin.faces.add({1, 0, 3});
  fin.faces.add({0, 1, 4});
  WeldReport report;
  Polyhedron mesh = weld(fin, as_a_file(), &report);
  EXPECT_EQ(report.split_vertices, 4);
  EXPECT_EQ(report.split_faces, 0);
  EXPECT_EQ(mesh.n_vertices(), 9u);
  EXPECT_EQ(mesh.n_faces(), 3u);
  expect_consistent(mesh);
  FaceSoup same_way;
  same_way.points = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}};
  same_way.faces.add({0, 1, 2});
  same_way.faces.add({0, 1, 3});
  mesh = weld(same_way, as_a_file(), &report);
  EXPECT_EQ(report.split_vertices, 0);
  EXPECT_EQ(report.split_faces, 1);
  EXPECT_EQ(mesh.n_vertices(), 7u);
  EXPECT_EQ(mesh.n_faces(), 2u);
  expect_consistent(mesh);
}

}  // namespace
}  // namespace sightline::meshing
