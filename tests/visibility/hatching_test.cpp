#include "visibility/hatching.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/input_error.h"
#include "visibility/appel.h"

namespace sightline::visibility {
namespace {

using meshing::Polyhedron;

// A unit square in z = 0 seen straight from above, 400 pixels a side, its
// vertex normals tilted so that under a white sun overhead (no ambient
// light, k_d = 1) the tone is cos = 0.1 along x = 0 and 0.9 along x = 1:
// Gouraud interpolation makes the tone 0.1 + 0.8 x over both triangles.
struct Ramp {
  Polyhedron mesh;
  View view;
  HatchOptions hatch;
};

Ramp ramp() {
  Ramp r;
  r.mesh.request_vertex_normals();
  auto vertex = [&](double x, double y, double tone) {
    const auto v = r.mesh.add_vertex({x, y, 0.0});
    r.mesh.set_normal(v, {std::sqrt(1.0 - tone * tone), 0.0, tone});
    return v;
  };
  const auto a = vertex(0, 0, 0.1), b = vertex(1, 0, 0.9), c = vertex(1, 1, 0.9),
             d = vertex(0, 1, 0.1);
  r.mesh.add_face(a, b, c);
  r.mesh.add_face(a, c, d);
  Camera camera;
  // Shifted by 5 pixels, so that no lattice line runs along the square's
  // sides: it spans pixels 195 to 595 each way.
  camera.eye = {0.5125, 0.4875, 5.0};
  camera.target = {0.5125, 0.4875, 0.0};
  camera.up = {0, 1, 0};
  camera.projection = Projection::orthographic;
  camera.ortho_height = 2.0;
  camera.width = camera.height = 800;  // 400 pixels a unit
  r.view = make_view(camera);
  Light sun;
  sun.directional = true;
  sun.direction = {0, 0, 1};
  r.hatch.shading.lights = {sun};
  r.hatch.shading.ambient = glm::dvec3(0.0);
  r.hatch.shading.material = {glm::dvec3(1.0), glm::dvec3(1.0), std::nullopt};
  return r;
}

// The visible length of each hatch layer.
std::vector<double> layer_lengths(const LineDrawing& d, int layers) {
  std::vector<double> length(layers, 0.0);
  for (const auto& p : d.visible)
    if (p.kind == EdgeKind::hatch) length.at(p.layer) += glm::length(p.b - p.a);
  return length;
}

// Given the ramp hatched with vertical lines (90 degrees) below 0.5 and
// horizontal lines (0 degrees) below 0.3, 10 pixels apart,
// Then the vertical family fills x < 0.5 (pixels 195 to 395: the lattice
// lines x = 200, 210, ..., 390, of 400 pixels each), and the horizontal one
// x < 0.25 (pixels 195 to 295: lines y = 200, ..., 590 of 100 pixels).
TEST(Hatching, StrokesFillExactlyTheRegionsBelowTheirLevels) {
  Ramp r = ramp();
  r.hatch.spacing = 10.0;
  r.hatch.angles = {90.0, 0.0};
  r.hatch.levels = {0.5, 0.3};
  HlrOptions options;
  options.hatch = r.hatch;
  const LineDrawing d = draw_appel(r.mesh, r.view, options);
  ASSERT_EQ(d.layers, (std::vector<std::string>{"hatch-1", "hatch-2"}));
  const auto length = layer_lengths(d, 2);
  EXPECT_NEAR(length[0], 20 * 400.0, 1e-6);
  EXPECT_NEAR(length[1], 40 * 100.0, 1e-6);
  for (const auto& p : d.visible) {
    if (p.kind != EdgeKind::hatch) continue;
    EXPECT_LE(std::max(p.a.x, p.b.x), p.layer == 0 ? 395.0 + 1e-9 : 295.0 + 1e-9);
  }
  // A level above every tone hatches the whole square; one below none.
  options.hatch->levels = {2.0, 0.05};
  const auto all = layer_lengths(draw_appel(r.mesh, r.view, options), 2);
  EXPECT_NEAR(all[0], 40 * 400.0, 1e-6);
  EXPECT_EQ(all[1], 0.0);
}

TEST(Hatching, RefusesBadOptionsNamingThem) {
  Ramp r = ramp();
  const ProjectedScene scene = project_scene(r.mesh, r.view);
  HatchOptions bad = r.hatch;
  bad.spacing = 0.0;
  EXPECT_THROW(hatch_lines(borrow_world(r.mesh), scene, bad, 0), core::InputError);
  bad = r.hatch;
  bad.levels.pop_back();
  EXPECT_THROW(hatch_lines(borrow_world(r.mesh), scene, bad, 0), core::InputError);
}

}  // namespace
}  // namespace sightline::visibility
