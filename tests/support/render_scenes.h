#pragma once

// The scenes every hidden-surface solver is run on: interpenetrating random
// boxes, the teapot (its handle and spout pierce the body) in perspective and
// orthographic views, a terrain, penetrating tetrahedra, coplanar overlapping
// squares, and an eye inside a scene (faces cut by the near plane).
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "meshing/heightfield.h"
#include "meshing/teapot.h"
#include "meshing/tessellate_surface.h"
#include "tests/support/scenes.h"
#include "visibility/camera.h"

namespace sightline::test {

struct RenderScene {
  std::string name;
  meshing::Polyhedron mesh;
  visibility::Camera camera;
};

inline visibility::Camera small_camera(const glm::dvec3& eye, const glm::dvec3& target = {0, 0, 0},
                                       double fov = 40.0) {
  visibility::Camera c;
  c.eye = eye;
  c.target = target;
  c.fov = fov;
  c.width = 160;
  c.height = 120;
  return c;
}

// A smooth terrain of 2 (n - 1)^2 triangles over [-1, 1]^2.
inline meshing::Polyhedron sine_terrain(int n) {
  meshing::Raster heights(n, n, 1);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const double u = 2.0 * x / (n - 1) - 1.0, v = 2.0 * y / (n - 1) - 1.0;
      heights.at(x, y) = static_cast<float>(0.25 * std::sin(3.1 * u) * std::cos(2.3 * v) +
                                            0.1 * std::sin(7 * u * v));
    }
  return meshing::heightfield_mesh(heights);
}

inline std::vector<RenderScene> render_scenes() {
  std::vector<RenderScene> scenes;
  std::mt19937 rng(7);
  scenes.push_back({"boxes", random_boxes(rng, 12), small_camera({5, -7, 4})});
  meshing::TessellationOptions t;
  t.grid_u = t.grid_v = 4;
  scenes.push_back({"teapot", meshing::tessellate(meshing::teapot(), t),
                    small_camera({4.5, -6.5, 4.0}, {0.2, 0.0, 1.4})});
  {
    visibility::Camera c = small_camera({-5, 7, 6});
    c.projection = visibility::Projection::orthographic;
    c.ortho_height = 4.5;
    scenes.push_back({"teapot_ortho", meshing::tessellate(meshing::teapot(), t), c});
  }
  scenes.push_back({"terrain", sine_terrain(17), small_camera({1.5, -2.5, 1.6}, {0, 0, 0}, 50.0)});
  {
    meshing::Polyhedron m;
    add_tetrahedron(m, {glm::dvec3(-1, -1, -1), {1, -1, -1}, {0, 1, -1}, {0, 0, 1}});
    add_tetrahedron(m, {glm::dvec3(-1, 0.8, 0.5), {1, 0.8, 0.5}, {0, -1.2, 0.2}, {0.2, 0, -1.3}});
    scenes.push_back({"penetrating_tetrahedra", std::move(m), small_camera({3, -4, 2})});
  }
  {
    meshing::Polyhedron m;
    add_floor(m, 1.0);
    add_polygon(m, {{-0.5, -0.5, 0.0}, {1.5, -0.5, 0.0}, {1.5, 1.5, 0.0}, {-0.5, 1.5, 0.0}});
    scenes.push_back({"coplanar_squares", std::move(m), small_camera({0.5, -3, 3})});
  }
  {
    // Random triangles through one another: cycles and penetrations everywhere.
    std::mt19937 r(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    meshing::Polyhedron m;
    for (int i = 0; i < 60; ++i) {
      const glm::dvec3 c(u(r), u(r), u(r));
      add_polygon(m,
                  {c + 0.6 * glm::dvec3(u(r), u(r), u(r)), c + 0.6 * glm::dvec3(u(r), u(r), u(r)),
                   c + 0.6 * glm::dvec3(u(r), u(r), u(r))});
    }
    scenes.push_back({"random_triangles", std::move(m), small_camera({2.5, -3.5, 2.0})});
  }
  {
    std::mt19937 inside(3);
    scenes.push_back({"eye_inside", random_boxes(inside, 10),
                      small_camera({0.3, -0.2, 0.1}, {2, 1, 0.5}, 70.0)});
  }
  return scenes;
}

}  // namespace sightline::test
