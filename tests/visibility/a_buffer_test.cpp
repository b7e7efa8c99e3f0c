// The A-buffer against the z-buffer at S times the image's size: the same face
// at every subsample, and the same colours within 2/255 once box-filtered.
#include <bit>
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "tests/support/render_scenes.h"
#include "tests/support/scenes.h"
#include "visibility/a_buffer.h"
#include "visibility/render.h"
#include "visibility/solvers.h"
#include "visibility/z_buffer.h"

namespace sightline::visibility {
namespace {

Camera scaled(Camera c, int s) {
  c.width *= s;
  c.height *= s;
  return c;
}

// Given every scene the solvers are tested on (interpenetrating boxes and
// tetrahedra, the teapot in both projections, a terrain, coplanar squares,
// random triangles through one another, an eye inside a scene),
// When the A-buffer resolves S x S subsamples a pixel for S = 1, 2, 3, 4, 8,
// Then at every subsample it shows the triangle the z-buffer shows at S times
// the size (bit for bit: the same fill rule, the same depths, ties to the
// earlier triangle), with its depth; the masks of a pixel are disjoint, one
// fragment per triangle seen.
TEST(ABuffer, EverySubsampleShowsTheZBuffersFaceAtSTimesTheSize) {
  for (const test::RenderScene& scene : test::render_scenes())
    for (const int s : {1, 2, 3, 4, 8}) {
      SCOPED_TRACE(scene.name + " S=" + std::to_string(s));
      SceneOptions options;
      options.line_queries = false;
      const ProjectedScene fine =
          project_scene(scene.mesh, make_view(scaled(scene.camera, s)), options);
      SolverStats zstats, astats;
      const VisibilityBuffer want = solve_z_buffer(fine, zstats);
      const FragmentBuffer fragments = solve_a_buffer_fragments(fine, s, astats);
      ASSERT_EQ(fragments.width, scene.camera.width);
      ASSERT_EQ(fragments.height, scene.camera.height);
      const VisibilityBuffer got = subsample_buffer(fine, fragments);
      ASSERT_EQ(got.width, want.width);
      ASSERT_EQ(got.height, want.height);
      int wrong = 0, covered = 0;
      for (std::size_t i = 0; i < want.triangle.size(); ++i) {
        covered += want.triangle[i] >= 0;
        if (got.triangle[i] != want.triangle[i] ||
            (want.triangle[i] >= 0 && got.depth[i] != want.depth[i]))
          ++wrong;
      }
      EXPECT_EQ(wrong, 0);
      EXPECT_GT(covered, 0);
      // The fragments of a pixel: disjoint masks, distinct triangles.
      for (std::size_t p = 0; p + 1 < fragments.first.size(); ++p) {
        std::uint64_t seen = 0;
        std::set<std::int32_t> triangles;
        for (std::uint32_t f = fragments.first[p]; f < fragments.first[p + 1]; ++f) {
          ASSERT_NE(fragments.mask[f], 0u);
          ASSERT_EQ(fragments.mask[f] & seen, 0u);
          seen |= fragments.mask[f];
          ASSERT_TRUE(triangles.insert(fragments.triangle[f]).second);
        }
      }
      EXPECT_GE(astats.get("fragments"), astats.get("resolved_fragments"));
      EXPECT_GT(astats.get("fragment_bytes"), 0u);
    }
}

// Given a triangle that fills the view in front of a grid of small squares
// (drawn before it in one mesh, after it in another),
// Then every pixel keeps exactly one fragment, the triangle's, covering all of
// its subsamples: a fragment covering a pixel discards those wholly behind it,
// and one wholly behind it is never kept.
TEST(ABuffer, APixelWhollyCoveredByOneTriangleIsOneFragment) {
  for (const bool front_first : {false, true}) {
    SCOPED_TRACE(front_first ? "front triangle first" : "front triangle last");
    meshing::Polyhedron mesh;
    const std::vector<glm::dvec3> front = {{-10, -10, 1}, {10, -10, 1}, {0, 10, 1}};
    if (front_first) test::add_polygon(mesh, front);
    test::add_floor_grid(mesh, 12, 0.0);
    if (!front_first) test::add_polygon(mesh, front);
    Camera c;
    c.eye = {0.1, 0.2, 5.0};
    c.target = {0.1, 0.2, 0.0};
    c.up = {0, 1, 0};
    c.fov = 30;
    c.width = 40;
    c.height = 30;
    const int s = 4;
    SceneOptions options;
    options.line_queries = false;
    options.cull_back_faces = false;
    const ProjectedScene fine = project_scene(mesh, make_view(scaled(c, s)), options);
    SolverStats stats;
    const FragmentBuffer fragments = solve_a_buffer_fragments(fine, s, stats);
    const int square = front_first ? 0 : static_cast<int>(mesh.n_faces()) - 1;
    for (int y = 0; y < c.height; ++y)
      for (int x = 0; x < c.width; ++x) {
        const std::size_t p = fragments.index(x, y);
        ASSERT_EQ(fragments.first[p + 1] - fragments.first[p], 1u) << x << "," << y;
        EXPECT_EQ(fine.triangles[fragments.triangle[fragments.first[p]]].face, square);
        EXPECT_EQ(fragments.mask[fragments.first[p]], 0xffffu);
      }
    EXPECT_EQ(stats.get("fragments"), std::uint64_t(c.width * c.height));
    EXPECT_EQ(stats.get("max_fragments_per_pixel"), 1u);
    EXPECT_GT(stats.get("discarded"), 0u);
  }
}

// Given the teapot (the handle and spout through the body) lit by a sun, and
// the terrain under a sky with haze,
// When rendered by the A-buffer at S = 4 and by the z-buffer at 4 times the
// size box-filtered (supersampling), in linear light,
// Then every pixel agrees within 2/255; with shadows too (the A-buffer tests
// them at each subsample it shades).
TEST(ABuffer, ColoursAreTheSupersampledZBuffersWithinTwoLevels) {
  const auto abuffer = *find_solver("abuffer");
  const auto zbuffer = *find_solver("zbuffer");
  for (const test::RenderScene& scene : test::render_scenes()) {
    if (scene.name != "teapot" && scene.name != "terrain" && scene.name != "boxes") continue;
    for (const bool shadows : {false, true}) {
      SCOPED_TRACE(scene.name + (shadows ? " with shadows" : ""));
      ShadingOptions shading;
      shading.sky = Sky{};
      shading.haze = scene.name == "terrain" ? 3.0 : 0.0;
      shading.shadows = shadows;
      shading.material.k_a = glm::dvec3(0.9, 0.6, 0.3);
      shading.material.k_d = glm::dvec3(0.9, 0.6, 0.3);
      Light sun;
      sun.directional = true;
      sun.direction = {-1.0, -0.4, 0.6};
      shading.lights = {sun};
      const View view = make_view(scene.camera);
      const Rendering a = render(scene.mesh, view, abuffer, shading, 4);
      const Rendering z = render(scene.mesh, view, zbuffer, shading, 4);
      ASSERT_EQ(a.image.width, scene.camera.width);
      double worst = 0.0;
      int partial = 0;
      for (int y = 0; y < a.image.height; ++y)
        for (int x = 0; x < a.image.width; ++x) {
          for (int ch = 0; ch < 3; ++ch)
            worst = std::max(worst, double(std::abs(a.image.at(x, y, ch) - z.image.at(x, y, ch))));
          const std::size_t p = a.fragments.index(x, y);
          partial += a.fragments.first[p + 1] - a.fragments.first[p] > 1 ||
                     (a.fragments.first[p + 1] == a.fragments.first[p] + 1 &&
                      a.fragments.mask[a.fragments.first[p]] != 0xffffu);
        }
      EXPECT_LE(worst, 2.0 / 255.0);
      EXPECT_GT(partial, 100);  // edges, where antialiasing shows
      if (shadows) {
        EXPECT_GT(a.shading.shadow_rays, 0u);
      }
    }
  }
}

}  // namespace
}  // namespace sightline::visibility
