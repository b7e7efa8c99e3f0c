// Shading against closed forms: a square lit at a known angle and distance.
#include <array>
#include <cmath>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "core/input_error.h"
#include "tests/support/scenes.h"
#include "visibility/edge_selection.h"
#include "visibility/ray_casting.h"
#include "visibility/render.h"
#include "visibility/solvers.h"
#include "visibility/world.h"
#include "visibility/z_buffer.h"

namespace sightline::visibility {
namespace {

// The square [-1, 1]^2 in the plane z = 0, one quad facing +z, with vertex
// normals +z.
meshing::Polyhedron unit_square() {
  meshing::Polyhedron mesh;
  test::add_floor(mesh, 1.0);
  for (auto v : mesh.vertices()) mesh.set_normal(v, {0.0, 0.0, 1.0});
  return mesh;
}

Camera looking_down() {
  Camera c;
  c.eye = {0.4, -1.1, 3.0};
  c.target = {0.0, 0.0, 0.0};
  c.up = {0.0, 1.0, 0.0};
  c.fov = 60.0;
  c.width = 64;
  c.height = 48;
  return c;
}

// Where the ray through the centre of pixel (x, y) meets the plane z = 0,
// from the camera's definition (DESIGN.md) rather than the library's matrices.
glm::dvec3 ground_point(const Camera& c, double x, double y) {
  const double ndc_x = 2.0 * (x + 0.5) / c.width - 1.0, ndc_y = 1.0 - 2.0 * (y + 0.5) / c.height;
  const double t = std::tan(glm::radians(c.fov) / 2.0);
  const glm::dvec3 forward = glm::normalize(c.target - c.eye);
  const glm::dvec3 right = glm::normalize(glm::cross(forward, c.up));
  const glm::dvec3 up = glm::cross(right, forward);
  const glm::dvec3 d = forward + ndc_x * t * double(c.width) / c.height * right + ndc_y * t * up;
  return c.eye - (c.eye.z / d.z) * d;
}

// An orthographic view straight down the z axis onto the origin, `height`
// world units from the image's top to its bottom, +y up in the image.
Camera straight_down(double height, int width, int pixels_high) {
  Camera c;
  c.eye = {0.0, 0.0, 10.0};
  c.target = {0.0, 0.0, 0.0};
  c.up = {0.0, 1.0, 0.0};
  c.projection = Projection::orthographic;
  c.ortho_height = height;
  c.width = width;
  c.height = pixels_high;
  return c;
}

// Shading by a white ambient light alone (one dark light), so that each pixel
// is the k_a of what it sees: `k_a` where no ramp colours it.
ShadingOptions ambient_only(const glm::dvec3& k_a) {
  ShadingOptions s;
  s.ambient = glm::dvec3(1.0);
  s.material = {k_a, glm::dvec3(0.0), std::nullopt};
  Light none;
  none.intensity = glm::dvec3(0.0);
  s.lights = {none};
  return s;
}

TEST(Shading, FlatIsTheClosedFormAtTheCentroid) {
  // Given a point light at a known position, with attenuation,
  const meshing::Polyhedron mesh = unit_square();
  ShadingOptions s;
  s.model = ShadingModel::flat;
  s.ambient = glm::dvec3(0.1, 0.2, 0.3);
  s.material.k_a = glm::dvec3(0.5);
  s.material.k_d = glm::dvec3(0.9, 0.6, 0.3);
  Light light;
  light.attenuation = {1.0, 0.5, 0.25};
  light.position = {0.3, -0.2, 2.0};
  light.intensity = {1.0, 0.8, 0.5};
  s.lights = {light};
  // When the square is rendered,
  const Rendering r = render(mesh, make_view(looking_down()), hidden_surface_solvers()[0], s);
  // Then every pixel of it has I_a k_a + f_att I_p k_d (N . L) at the centroid.
  const double d = glm::length(light.position);
  const double f = std::min(1.0, 1.0 / (1.0 + 0.5 * d + 0.25 * d * d));
  const glm::dvec3 want =
      s.ambient * s.material.k_a + f * light.intensity * s.material.k_d * (2.0 / d);
  int covered = 0;
  for (int y = 0; y < r.image.height; ++y)
    for (int x = 0; x < r.image.width; ++x) {
      if (r.buffer.triangle[r.buffer.index(x, y)] < 0) continue;
      ++covered;
      for (int ch = 0; ch < 3; ++ch) ASSERT_NEAR(r.image.at(x, y, ch), want[ch], 1e-6);
    }
  EXPECT_GT(covered, 500);
}

TEST(Shading, GouraudInterpolatesTheVertexIntensitiesInSpace) {
  // Given a square whose vertex intensities differ (a near point light),
  const meshing::Polyhedron mesh = unit_square();
  ShadingOptions s;
  s.ambient = glm::dvec3(0.05);
  s.material.k_a = s.material.k_d = glm::dvec3(1.0);
  Light light;
  light.position = {-0.8, 0.6, 0.7};
  s.lights = {light};
  const Camera camera = looking_down();
  const Rendering r = render(mesh, make_view(camera), hidden_surface_solvers()[0], s);
  // Then at each pixel, the colour is the barycentric mix (in world space:
  // perspective-correct) of the closed-form intensities at the corners of its
  // triangle, found from the pixel's own ray.
  auto intensity = [&](const glm::dvec3& p) {
    const glm::dvec3 l = light.position - p;
    return 0.05 + std::max(0.0, l.z / glm::length(l));
  };
  int checked = 0;
  for (int y = 0; y < r.image.height; ++y)
    for (int x = 0; x < r.image.width; ++x) {
      const int k = r.buffer.triangle[r.buffer.index(x, y)];
      if (k < 0) continue;
      const glm::dvec3 p = ground_point(camera, x, y);
      std::array<glm::dvec3, 3> corner;
      for (int i = 0; i < 3; ++i)
        corner[i] = meshing::to_glm(mesh.point(mesh.vertex_handle(r.scene.triangles[k].vertex[i])));
      const double area = glm::cross(corner[1] - corner[0], corner[2] - corner[0]).z;
      const double w0 = glm::cross(corner[1] - p, corner[2] - p).z / area;
      const double w1 = glm::cross(corner[2] - p, corner[0] - p).z / area;
      const double w2 = 1.0 - w0 - w1;
      const double want =
          w0 * intensity(corner[0]) + w1 * intensity(corner[1]) + w2 * intensity(corner[2]);
      ASSERT_NEAR(r.image.at(x, y, 0), want, 1e-5) << "pixel " << x << ", " << y;
      ++checked;
    }
  EXPECT_GT(checked, 500);
}

TEST(Shading, DirectionalLightsAddAndIgnoreDistance) {
  const meshing::Polyhedron mesh = unit_square();
  ShadingOptions s;
  s.ambient = glm::dvec3(0.0);
  s.material.k_d = glm::dvec3(1.0);
  Light a, b;
  a.attenuation = b.attenuation = {0.0, 0.0, 5.0};  // would darken point lights; not these
  a.directional = b.directional = true;
  a.direction = {0.0, 0.0, 3.0};  // straight down: N . L = 1
  a.intensity = {0.25, 0.0, 0.0};
  b.direction = {1.0, 0.0, 1.0};  // at 45 degrees
  b.intensity = {0.0, 0.5, 0.0};
  s.lights = {a, b};
  const Rendering r = render(mesh, make_view(looking_down()), hidden_surface_solvers()[0], s);
  const int x = r.image.width / 2, y = r.image.height / 2;
  ASSERT_GE(r.buffer.triangle[r.buffer.index(x, y)], 0);
  EXPECT_NEAR(r.image.at(x, y, 0), 0.25, 1e-6);
  EXPECT_NEAR(r.image.at(x, y, 1), 0.5 / std::sqrt(2.0), 1e-6);
  EXPECT_NEAR(r.image.at(x, y, 2), 0.0, 1e-6);
}

TEST(Shading, LightsTheSideOfAnOpenSurfaceThatIsSeen) {
  // Given the square seen from below, with a light below it,
  const meshing::Polyhedron mesh = unit_square();
  Camera c = looking_down();
  c.eye.z = -3.0;
  ShadingOptions s;
  s.ambient = glm::dvec3(0.0);
  s.material.k_d = glm::dvec3(1.0);
  s.model = ShadingModel::flat;
  Light below;
  below.directional = true;
  below.direction = {0.0, 0.0, -1.0};
  s.lights = {below};
  const Rendering r = render(mesh, make_view(c), hidden_surface_solvers()[0], s);
  const int x = r.image.width / 2, y = r.image.height / 2;
  ASSERT_GE(r.buffer.triangle[r.buffer.index(x, y)], 0);
  // Then two-sided lighting lights it fully; one-sided leaves it dark.
  EXPECT_NEAR(r.image.at(x, y, 0), 1.0, 1e-6);
  s.two_sided = false;
  const Rendering dark = render(mesh, make_view(c), hidden_surface_solvers()[0], s);
  EXPECT_NEAR(dark.image.at(x, y, 0), 0.0, 1e-6);
}

TEST(Shading, BackgroundWhereNothingIsSeen) {
  const meshing::Polyhedron mesh = unit_square();
  ShadingOptions s;
  s.background = {0.1, 0.2, 0.3};
  const Rendering r = render(mesh, make_view(looking_down()), hidden_surface_solvers()[0], s);
  ASSERT_LT(r.buffer.triangle[0], 0);
  EXPECT_NEAR(r.image.at(0, 0, 2), 0.3, 1e-7);
}

// Given a black triangle on a white background, seen orthographically 40 x 30
// pixels, its corners at no subsample's centre,
// When it is rendered with S x S subsamples by every solver,
// Then each pixel is white less the share of its S^2 subsample centres
// ((x + (i + 0.5) / S, y + (j + 0.5) / S)) that lie inside the triangle's
// image, counted here with the triangle's projected corners.
TEST(Render, AntialiasedPixelsAreTheShareOfTheirSubsamplesCovered) {
  meshing::Polyhedron mesh;
  test::add_polygon(mesh, {{-1.7, -1.1, 0.0}, {1.9, -0.4, 0.0}, {-0.3, 1.3, 0.0}});
  const View view = make_view(straight_down(3.1, 40, 30));
  std::array<glm::dvec2, 3> p;
  for (int k = 0; k < 3; ++k) {
    const auto v = mesh.vertex_handle(k);
    p[k] = glm::dvec2(view.to_image(view.to_view(meshing::to_glm(mesh.point(v)))));
  }
  auto inside = [&](const glm::dvec2& q) {
    auto side = [&](const glm::dvec2& a, const glm::dvec2& b) {
      return (b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x);
    };
    const double s0 = side(p[0], p[1]), s1 = side(p[1], p[2]), s2 = side(p[2], p[0]);
    return (s0 > 0 && s1 > 0 && s2 > 0) || (s0 < 0 && s1 < 0 && s2 < 0);
  };
  ShadingOptions shading;
  shading.material = {glm::dvec3(0.0), glm::dvec3(0.0), std::nullopt};
  shading.background = glm::dvec3(1.0);
  const int s = 3;
  for (const auto& solver : hidden_surface_solvers()) {
    SCOPED_TRACE(solver.name);
    const Rendering r = render(mesh, view, solver, shading, s);
    ASSERT_EQ(r.image.width, 40);
    int partly = 0;
    for (int y = 0; y < 30; ++y)
      for (int x = 0; x < 40; ++x) {
        int covered = 0;
        for (int j = 0; j < s; ++j)
          for (int i = 0; i < s; ++i) covered += inside({x + (i + 0.5) / s, y + (j + 0.5) / s});
        partly += covered > 0 && covered < s * s;
        EXPECT_NEAR(r.image.at(x, y, 0), 1.0 - double(covered) / (s * s), 1e-6) << x << "," << y;
      }
    EXPECT_GT(partly, 30);
  }
  EXPECT_THROW(render(mesh, view, hidden_surface_solvers()[0], shading, kMaxAntialias + 1),
               core::InputError);
}

// Given a square of ambient grey 0.5 facing the eye 6 units away (and a
// small view upward past it), with a sky and haze D = 4,
// Then a background pixel is the sky graded by the sine of its ray's
// elevation, and a pixel of the square is its grey blended toward the
// horizon by 1 - exp(-distance / D), the distance from the eye to the point
// of the square on the pixel's ray.
TEST(Render, TheSkyIsGradedByElevationAndHazeGrowsWithDistance) {
  meshing::Polyhedron mesh;
  test::add_polygon(mesh, {{-1, 6, -1}, {1, 6, -1}, {1, 6, 1}, {-1, 6, 1}});  // facing -y
  Camera c;
  c.eye = {0, 0, 0};
  c.target = {0, 1, 0.3};
  c.up = {0, 0, 1};
  c.fov = 60;
  c.width = 48;
  c.height = 36;
  const View view = make_view(c);
  ShadingOptions shading = ambient_only(glm::dvec3(0.5));
  shading.sky = Sky{};
  shading.haze = 4.0;
  const Rendering r = render(mesh, view, hidden_surface_solvers()[0], shading);
  int sky = 0, hazy = 0;
  for (int y = 0; y < 36; ++y)
    for (int x = 0; x < 48; ++x) {
      const glm::dvec3 d = glm::normalize(pixel_ray(view, x + 0.5, y + 0.5).direction);
      const bool on_square = r.buffer.triangle[r.buffer.index(x, y)] >= 0;
      glm::dvec3 expected;
      if (!on_square) {
        expected = glm::mix(shading.sky->horizon, shading.sky->zenith, std::max(d.z, 0.0));
        ++sky;
      } else {
        const double distance = 6.0 / d.y;  // to the plane y = 6 along the ray
        expected = glm::mix(glm::dvec3(0.5), shading.sky->horizon, 1.0 - std::exp(-distance / 4.0));
        ++hazy;
      }
      for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(r.image.at(x, y, ch), expected[ch], 1e-5);
    }
  EXPECT_GT(sky, 100);
  EXPECT_GT(hazy, 100);
}

// Whether the ray p + t d, t > 0, meets the closed box [lo, hi] (slabs).
bool ray_meets_box(const glm::dvec3& p, const glm::dvec3& d, const glm::dvec3& lo,
                   const glm::dvec3& hi) {
  double t0 = 0.0, t1 = 1e300;
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0.0) {
      if (p[a] < lo[a] || p[a] > hi[a]) return false;
      continue;
    }
    double ta = (lo[a] - p[a]) / d[a], tb = (hi[a] - p[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 <= t1;
}

// The view of the shadow tests: a unit box on a floor, seen from above and
// in front, in perspective.
Camera over_the_box(int width, int height) {
  Camera c;
  c.eye = {0.4, -3.5, 6.0};
  c.target = {0.5, 0.6, 0.0};
  c.up = {0, 0, 1};
  c.fov = 50;
  c.width = width;
  c.height = height;
  return c;
}

// Their sun: low, from the front right, of intensity 0.7.
Light box_sun() {
  Light sun;
  sun.directional = true;
  sun.direction = {1.0, 0.7, 1.3};
  sun.intensity = glm::dvec3(0.7);
  return sun;
}

// Given a unit box standing on a floor under a sun, seen from above in
// perspective, with flat shading, ambient 0.2 and the sun's light 0.7,
// Then every floor pixel is in shadow exactly when the ray from its floor
// point toward the sun meets the box (the box's projection along the sun's
// direction), up to the pixels that a shadow edge crosses (whose corners
// disagree); the shadow reaches the foot of the box (no light leaks through
// the concave corner where the box meets the floor); the faces turned to the
// sun are lit wholly (none shadows itself) and those turned away are ambient.
// For every solver with S = 1 and for the A-buffer at S = 4 (whose pixels then
// take the lit share of their subsamples).
TEST(Shadows, ABoxOnAPlaneCastsItsProjectionAlongTheSun) {
  const glm::dvec3 lo(-0.5, -0.5, 0.0), hi(0.5, 0.5, 1.0);
  meshing::Polyhedron mesh;
  test::add_floor(mesh, 4.0);
  test::add_box(mesh, lo, hi);
  const Camera c = over_the_box(200, 150);
  const View view = make_view(c);
  ShadingOptions s;
  s.model = ShadingModel::flat;
  s.ambient = glm::dvec3(0.2);
  s.material = {glm::dvec3(1.0), glm::dvec3(1.0), std::nullopt};
  const Light sun = box_sun();
  s.lights = {sun};
  s.shadows = true;
  const glm::dvec3 l = glm::normalize(sun.direction);
  const double floor_lit = 0.2 + 0.7 * l.z;
  auto shadowed = [&](double px, double py) {
    return ray_meets_box(ground_point(c, px, py), l, lo, hi);
  };
  // ground_point takes a pixel's centre; the pixel (x, y) spans the centres
  // of (x - 1/2, y - 1/2) to (x + 1/2, y + 1/2). Crossed: on a 9 x 9 grid over
  // it, not all the same.
  auto crossed = [&](int x, int y) {
    const bool centre = shadowed(x, y);
    for (int j = 0; j <= 8; ++j)
      for (int i = 0; i <= 8; ++i)
        if (shadowed(x - 0.5 + i / 8.0, y - 0.5 + j / 8.0) != centre) return true;
    return false;
  };
  for (const auto& solver : hidden_surface_solvers()) {
    const int samples = solver.fragments ? 4 : 1;
    SCOPED_TRACE(std::string(solver.name));
    const Rendering r = render(mesh, view, solver, s, samples);
    const VisibilityBuffer seen =
        solver.fragments ? subsample_buffer(r.scene, r.fragments) : r.buffer;
    int in_shadow = 0, lit = 0, at_foot = 0, box_lit = 0, box_dark = 0;
    for (int y = 0; y < c.height; ++y)
      for (int x = 0; x < c.width; ++x) {
        // The faces seen at the pixel's subsamples: all one face, or skip.
        std::set<int> faces;
        for (int j = 0; j < samples; ++j)
          for (int i = 0; i < samples; ++i) {
            const int k = seen.triangle[seen.index(samples * x + i, samples * y + j)];
            faces.insert(k < 0 ? -1 : r.scene.triangles[k].face);
          }
        if (faces.size() != 1 || *faces.begin() < 0) continue;
        const int face = *faces.begin();
        const double got = r.image.at(x, y, 0);
        if (face == 0) {
          if (crossed(x, y)) continue;
          const bool dark = shadowed(x, y);
          EXPECT_NEAR(got, dark ? 0.2 : floor_lit, 1e-6) << x << "," << y;
          (dark ? in_shadow : lit) += 1;
          const glm::dvec3 g = ground_point(c, x, y);
          at_foot += dark && std::max(std::abs(g.x), std::abs(g.y)) < 0.6;
        } else {
          glm::dvec3 centroid;
          const glm::dvec3 n = glm::normalize(face_normal(mesh, mesh.face_handle(face), &centroid));
          const double cosine = glm::dot(n, l);
          EXPECT_NEAR(got, 0.2 + 0.7 * std::max(cosine, 0.0), 1e-6) << x << "," << y;
          (cosine > 0.0 ? box_lit : box_dark) += 1;
        }
      }
    EXPECT_GT(in_shadow, 400);
    EXPECT_GT(lit, 3000);
    EXPECT_GT(at_foot, 5);
    EXPECT_GT(box_lit, 400);
    EXPECT_GT(box_dark, 100);
  }
}

// Given a box on a floor under a sun, as a world rendered with shadows
// Then the world's shadow hierarchy is built by the first image alone (the
// next reports no build), a copy of the world shares it, a world of another
// mesh gets its own, and every image equals the one a mesh's render (which
// builds a hierarchy for itself) gives.
TEST(Shadows, AWorldBuildsItsShadowHierarchyOnce) {
  meshing::Polyhedron mesh, other;
  test::add_floor(mesh, 4.0);
  test::add_box(mesh, {-0.5, -0.5, 0.0}, {0.5, 0.5, 1.0});
  test::add_box(other, {-0.5, -0.5, 0.0}, {0.5, 0.5, 1.0});
  const View view = make_view(over_the_box(64, 48));
  ShadingOptions s;
  s.lights = {box_sun()};
  s.shadows = true;
  const auto& zbuffer = hidden_surface_solvers()[0];
  const Rendering alone = render(mesh, view, zbuffer, s);
  EXPECT_GT(alone.shading.shadow_build_ms, 0.0);
  World world = borrow_world(mesh);
  const Rendering first = render(world, view, zbuffer, s);
  const Rendering second = render(world, view, zbuffer, s);
  EXPECT_GT(first.shading.shadow_build_ms, 0.0);
  EXPECT_EQ(second.shading.shadow_build_ms, 0.0);
  EXPECT_GT(second.shading.shadow_rays, 1000u);
  for (const Rendering* r : {&first, &second})
    for (std::size_t i = 0; i < alone.image.values.size(); ++i)
      ASSERT_EQ(r->image.values[i], alone.image.values[i]) << i;
  const World copy = world;
  EXPECT_EQ(shadow_hierarchy(copy).get(), shadow_hierarchy(world).get());
  World moved = world;
  moved.mesh = borrow_world(other).mesh;
  const auto own = shadow_hierarchy(moved);
  EXPECT_EQ(own->triangle_count(), 12u);
  EXPECT_EQ(shadow_hierarchy(moved).get(), own.get());
}

// Given a plane rising from z = 0 to z = 2 across x in [-1, 1] (a grid of
// quads), seen from straight above, lit by ambient light alone,
// Then with a ramp by height of two stops every pixel is the ramp's colour at
// the height under its centre (vertex colours interpolated: exact where the
// colour is linear); the relative terrain ramp gives its first stop at the
// foot and its last at the top; a ramp by slope colours the plane by its
// angle, 45 degrees.
TEST(Shading, ARampColoursByHeightOrSlope) {
  meshing::Polyhedron mesh;
  test::add_floor_grid(mesh, 8);
  for (auto v : mesh.vertices()) {
    auto p = mesh.point(v);
    p = {p[0] / 4.0, p[1] / 4.0, p[0] / 4.0 + 1.0};  // z = x + 1 over [-1, 1]^2
    mesh.set_point(v, p);
  }
  const View view = make_view(straight_down(1.8, 48, 48));
  ShadingOptions s = ambient_only(glm::dvec3(1.0));
  // The world x under pixel column x (orthographic, 1.8 units over 48 px).
  auto height = [&](int x) { return (x + 0.5) / 48.0 * 1.8 - 0.9 + 1.0; };
  ColourRamp two;
  two.stops = {{0.0, glm::dvec3(0.0)}, {2.0, glm::dvec3(1.0, 0.5, 0.25)}};
  s.material.ramp = two;
  for (const ShadingModel model : {ShadingModel::gouraud}) {
    s.model = model;
    const Rendering r = render(mesh, view, hidden_surface_solvers()[0], s);
    for (int y = 0; y < 48; ++y)
      for (int x = 0; x < 48; ++x) {
        const glm::dvec3 want = two.at(height(x));
        for (int ch = 0; ch < 3; ++ch)
          EXPECT_NEAR(r.image.at(x, y, ch), want[ch], 1e-5) << x << "," << y;
      }
  }
  // The relative terrain ramp: z spans [0, 2], so a vertex at world x takes
  // the ramp at (x + 1) / 2, and a pixel the mix of the vertex columns (every
  // 0.25) on either side of it.
  s.material.ramp = terrain_ramp();
  {
    const Rendering r = render(mesh, view, hidden_surface_solvers()[0], s);
    for (int x = 0; x < 48; ++x) {
      const double wx = height(x) - 1.0;
      const double x0 = std::floor(wx / 0.25) * 0.25, x1 = x0 + 0.25;
      const glm::dvec3 want = glm::mix(terrain_ramp().at((x0 + 1.0) / 2.0),
                                       terrain_ramp().at((x1 + 1.0) / 2.0), (wx - x0) / 0.25);
      for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(r.image.at(x, 17, ch), want[ch], 1e-5) << x;
    }
  }
  // By slope: every vertex normal is 45 degrees from z.
  ColourRamp slope;
  slope.of = RampOf::slope;
  slope.stops = {{0.0, glm::dvec3(0.0)}, {90.0, glm::dvec3(1.0)}};
  s.material.ramp = slope;
  for (auto v : mesh.vertices()) mesh.set_normal(v, {-std::sqrt(0.5), 0.0, std::sqrt(0.5)});
  for (const ShadingModel model : {ShadingModel::flat, ShadingModel::gouraud}) {
    s.model = model;
    const Rendering r = render(mesh, view, hidden_surface_solvers()[0], s);
    EXPECT_NEAR(r.image.at(20, 20, 0), 0.5, 1e-9);
    EXPECT_NEAR(r.image.at(40, 7, 1), 0.5, 1e-9);
  }
}

}  // namespace
}  // namespace sightline::visibility
