// Fractal terrain (fBm by diamond-square, 513 x 513 samples) shaded in a low
// sun with a cool fill light: terrain.png.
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
  shading.material.k_a = shading.material.k_d = {0.55, 0.5, 0.4};
  visibility::Light sun;
  sun.directional = true;
  sun.direction = {-1.0, -0.4, 0.5};
  sun.intensity = {1.0, 0.9, 0.75};
  visibility::Light sky = sun;
  sky.direction = {0.5, 1.0, 1.0};
  sky.intensity = {0.15, 0.2, 0.3};
  shading.lights = {sun, sky};

  const auto zbuffer = visibility::hidden_surface_solvers()[0];
  meshing::write_raster(
      visibility::render(terrain, visibility::make_view(camera), zbuffer, shading).image,
      "terrain.png");
}
