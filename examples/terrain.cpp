// Fractal terrain (fBm by diamond-square, 513 x 513 samples) coloured by the
// built-in terrain ramp, in a low sun that casts shadows, under a sky with
// haze, antialiased by the A-buffer: terrain.png.
#include <sightline/fractals/terrain.h>
#include <sightline/meshing/raster.h>
#include <sightline/visibility/render.h>

int main() {
  using namespace sightline;
  fractals::TerrainOptions t;
  t.size = 513;
  t.fbm.hurst = 0.8;
  t.fbm.seed = 7;
  t.scale = {1.0, 1.0, 0.9};
  const meshing::Polyhedron terrain = fractals::terrain_mesh(t, "the terrain");

  visibility::Camera camera;
  camera.eye = {2.3, -2.9, 1.8};
  camera.target = {0.0, 0.0, -0.15};
  camera.fov = 40.0;
  camera.width = 1024;
  camera.height = 640;

  visibility::ShadingOptions shading;
  shading.material.k_a = shading.material.k_d = glm::dvec3(1.0);
  shading.material.ramp = visibility::terrain_ramp();
  visibility::Light sun;
  sun.directional = true;
  sun.direction = {-1.0, -0.4, 0.5};
  sun.intensity = {1.1, 1.0, 0.85};
  shading.lights = {sun};
  shading.ambient = {0.15, 0.18, 0.24};
  shading.shadows = true;
  shading.sky = visibility::Sky{};
  shading.haze = 12.0;

  const auto abuffer = *visibility::find_solver("abuffer");
  meshing::write_raster(
      visibility::render(terrain, visibility::make_view(camera), abuffer, shading, 4).image,
      "terrain.png");
}
