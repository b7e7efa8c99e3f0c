#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "fractals/midpoint_displacement.h"
#include "meshing/raster.h"

namespace sightline::fractals {

// fBm as a sum of octaves of gradient noise: octave k has frequency
// frequency * 2^k (cycles per world unit) and amplitude a_0 2^(-k H), which
// gives the variogram lag^(2H) between the finest and the coarsest
// wavelength; a_0 is set from sigma so that heights far apart differ with
// variance about sigma^2, as in diamond_square.
struct NoiseOptions {
  FbmOptions fbm;
  double frequency = 1.0;  // octave 0, cycles per world unit
  int octaves = 0;         // 0: as many as the sample spacing resolves
};

// The largest number of octaves (frequency * 2^47 is beyond any window).
constexpr int kMaxOctaves = 48;

// A window of the world plane sampled by a heightfield: columns from lo.x to
// hi.x, rows from hi.y (row 0) down to lo.y, corners included.
struct Window {
  glm::dvec2 lo{-1.0, -1.0};
  glm::dvec2 hi{1.0, 1.0};
};

// Perlin's improved gradient noise in 2D (Perlin, "Improving noise",
// SIGGRAPH 2002): zero at the lattice points, quintic fade, one of eight
// gradients per lattice point from counter_hash(seed, ...). In about [-1, 1].
double gradient_noise(std::uint64_t seed, glm::dvec2 p);

// The fBm at world point p from the first `octaves` octaves.
double fbm_noise(const NoiseOptions& options, glm::dvec2 p, int octaves);

// options.octaves if set; otherwise the octaves whose wavelength is at least
// two sample spacings (at least 1, at most kMaxOctaves).
int noise_octaves(const NoiseOptions& options, double spacing);

// Heights of fbm_noise over `window` at columns x rows samples (at least 2 x
// 2), octaves from noise_octaves with the finer sample spacing. Any window at
// any resolution: where the samples of two windows coincide, their heights
// agree octave by octave, and a finer window only adds octaves (infinite
// detail). Parallel over rows; bit-identical for a seed. Throws
// core::InputError for a bad window, size or options.
meshing::Raster fbm_noise_heightfield(const NoiseOptions& options, const Window& window,
                                      int columns, int rows);

// Throws core::InputError unless the window is finite and non-empty, the
// size is 2..65536 a side, and the options are valid.
void check_noise(const NoiseOptions& options, const Window& window, int columns, int rows);

}  // namespace sightline::fractals
