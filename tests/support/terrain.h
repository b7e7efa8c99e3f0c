#pragma once

// Fractal terrain for the visibility benchmarks: fBm by octaves of gradient
// noise (H = 0.8, sigma 0.5, as `sightline fractal terrain --method noise`)
// over [-1, 1]^2 with z up, as a triangle mesh of 2 (n-1)^2 faces.
#include "fractals/fbm_noise.h"
#include "meshing/heightfield.h"

namespace sightline::test {

inline meshing::Polyhedron fbm_terrain(int n, std::uint64_t seed = 1) {
  const fractals::NoiseOptions options{{0.8, 0.5, seed}, 0.5, 0};
  return meshing::heightfield_mesh(fractals::fbm_noise_heightfield(options, {}, n, n));
}

}  // namespace sightline::test
