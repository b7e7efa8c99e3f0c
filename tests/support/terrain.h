#pragma once

// Fractal terrain for the visibility benchmarks: fBm by octaves of gradient
// noise (H = 0.8, sigma 0.5, as `sightline fractal terrain --method noise`)
// over [-1, 1]^2 with z up, as a triangle mesh of 2 (n-1)^2 faces.
#include "fractals/fbm_noise.h"
#include "fractals/midpoint_displacement.h"
#include "meshing/heightfield.h"
#include "visibility/camera.h"

namespace sightline::test {

inline meshing::Polyhedron fbm_terrain(int n, std::uint64_t seed = 1) {
  const fractals::NoiseOptions options{{0.8, 0.5, seed}, 0.5, 0};
  return meshing::heightfield_mesh(fractals::fbm_noise_heightfield(options, {}, n, n));
}

// Diamond-square terrain (H = 0.8, sigma 0.5) on (2^level + 1)^2 samples:
// 2 4^level triangles (level 10: 2.1M, level 11: 8.4M), as the hidden-surface
// peers were measured on.
inline meshing::Polyhedron diamond_square_terrain(int level, std::uint64_t seed = 1) {
  return meshing::heightfield_mesh(fractals::diamond_square(level, {0.8, 0.5, seed}));
}

// A 1920 x 1080 perspective view of the terrain over [-1, 1]^2.
inline visibility::Camera terrain_camera(int width = 1920, int height = 1080) {
  visibility::Camera c;
  c.eye = {1.6, -2.4, 1.4};
  c.target = {0.0, 0.0, -0.1};
  c.fov = 40.0;
  c.width = width;
  c.height = height;
  return c;
}

}  // namespace sightline::test
