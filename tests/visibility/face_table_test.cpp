// The face table against closed forms, and the world that keeps it.
#include <gtest/gtest.h>

#include "tests/support/scenes.h"
#include "visibility/face_table.h"
#include "visibility/projected_scene.h"
#include "visibility/render.h"
#include "visibility/solvers.h"
#include "visibility/world.h"

namespace sightline::visibility {
namespace {

// A tetrahedron (closed) beside a unit floor quad (open).
meshing::Polyhedron tetrahedron_and_floor() {
  meshing::Polyhedron mesh;
  test::add_tetrahedron(mesh, {{{0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {0.2, 0.2, 2}}});
  test::add_floor(mesh, 1.0);
  return mesh;
}

Camera looking_down(int width, int height) {
  Camera c;
  c.eye = {2.5, -3.0, 4.0};
  c.target = {0.0, 0.0, 0.5};
  c.up = {0.0, 0.0, 1.0};
  c.width = width;
  c.height = height;
  return c;
}

// Given a closed tetrahedron and an open quad,
// Then a triangle's entry holds its corners from the target of its halfedge
// around, its normal the cross product of two edges (Newell's sums for a
// triangle), its centroid the corners' mean, and no boundary; the quad's
// holds no corners, the normal of twice its area and the boundary.
TEST(FaceTable, HoldsNormalsCentroidsCornersAndTheBoundary) {
  const meshing::Polyhedron mesh = tetrahedron_and_floor();
  const FaceTable table = face_table(mesh);
  ASSERT_EQ(table.size(), 5u);
  for (int i = 0; i < 4; ++i) {
    const auto f = mesh.face_handle(i);
    const auto first = mesh.to_vertex_handle(mesh.halfedge_handle(f));
    const auto second = mesh.to_vertex_handle(mesh.next_halfedge_handle(mesh.halfedge_handle(f)));
    const auto& c = table.triangle[i];
    EXPECT_EQ(c[0], first.idx());
    EXPECT_EQ(c[1], second.idx());
    const glm::dvec3 a = meshing::to_glm(mesh.point(mesh.vertex_handle(c[0])));
    const glm::dvec3 b = meshing::to_glm(mesh.point(mesh.vertex_handle(c[1])));
    const glm::dvec3 d = meshing::to_glm(mesh.point(mesh.vertex_handle(c[2])));
    const glm::dvec3 n = glm::cross(b - a, d - a);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(table.normal[i][k], n[k], 1e-14);
      EXPECT_NEAR(table.centroid[i][k], (a[k] + b[k] + d[k]) / 3.0, 1e-15);
    }
    EXPECT_GT(glm::dot(n, table.centroid[i] - glm::dvec3(0.3, 0.3, 1.25)), 0.0);  // outward
    EXPECT_EQ(table.on_boundary[i], 0);
  }
  EXPECT_EQ(table.triangle[4], (std::array<int, 3>{-1, -1, -1}));
  EXPECT_EQ(table.normal[4], glm::dvec3(0.0, 0.0, 8.0));  // twice the area of the 2 x 2 square
  EXPECT_EQ(table.centroid[4], glm::dvec3(0.0));
  EXPECT_EQ(table.on_boundary[4], 1);
}

// Given the same mesh seen from above the floor, the near plane cutting it,
// Then the lean projection, which reads the triangles' corners from a given
// table, makes the triangles that the projection for line queries makes by
// walking each face (its own table made): the same facing, corners, points,
// planes and faces.
TEST(FaceTable, AGivenTableProjectsAsTheFacesWalked) {
  const meshing::Polyhedron mesh = tetrahedron_and_floor();
  Camera c = looking_down(40, 30);
  c.eye = {0.1, 0.0, 0.3};  // above the floor, which runs behind the eye
  c.target = {0.2, 1.0, 1.0};
  SceneOptions walked;
  SceneOptions given;
  given.line_queries = false;
  given.faces = std::make_shared<const FaceTable>(face_table(mesh));
  const ProjectedScene a = project_scene(mesh, make_view(c), walked);
  const ProjectedScene b = project_scene(mesh, make_view(c), given);
  EXPECT_EQ(b.faces.get(), given.faces.get());
  EXPECT_NE(a.faces, nullptr);
  EXPECT_EQ(a.facing, b.facing);
  EXPECT_EQ(a.culled_faces, b.culled_faces);
  EXPECT_EQ(a.clipped_faces, 1);  // the floor
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  ASSERT_GT(a.triangles.size(), 3u);
  for (std::size_t k = 0; k < a.triangles.size(); ++k) {
    EXPECT_EQ(a.triangles[k].p, b.triangles[k].p);
    EXPECT_EQ(a.triangles[k].vertex, b.triangles[k].vertex);
    EXPECT_EQ(a.triangles[k].plane, b.triangles[k].plane);
    EXPECT_EQ(a.triangles[k].face, b.triangles[k].face);
  }
}

// Given a world rendered twice,
// Then it made its face table once, its copies share it, a copy with another
// mesh makes one of that mesh, and the images equal those of a render that
// made its own.
TEST(FaceTable, AWorldMakesItOnceForEveryFrame) {
  const meshing::Polyhedron mesh = tetrahedron_and_floor();
  meshing::Polyhedron other;
  test::add_box(other, {-0.5, -0.5, 0.0}, {0.5, 0.5, 1.0});
  const View view = make_view(looking_down(48, 36));
  const auto& zbuffer = hidden_surface_solvers()[0];
  const Rendering alone = render(mesh, view, zbuffer);
  World world = borrow_world(mesh);
  const Rendering first = render(world, view, zbuffer);
  const auto table = face_table(world);
  const Rendering second = render(world, view, zbuffer);
  EXPECT_EQ(first.scene.faces.get(), table.get());
  EXPECT_EQ(second.scene.faces.get(), table.get());
  EXPECT_NE(alone.scene.faces.get(), table.get());
  for (const Rendering* r : {&first, &second}) ASSERT_EQ(r->image.values, alone.image.values);
  const World copy = world;
  EXPECT_EQ(face_table(copy).get(), table.get());
  World moved = world;
  moved.mesh = borrow_world(other).mesh;
  const auto own = face_table(moved);
  EXPECT_EQ(own->size(), 6u);
  EXPECT_EQ(face_table(moved).get(), own.get());
  // (The copies share one cache: the world's own mesh is made again.)
  EXPECT_EQ(face_table(world)->size(), 5u);
}

}  // namespace
}  // namespace sightline::visibility
