#pragma once

#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "fractals/fbm_noise.h"
#include "fractals/midpoint_displacement.h"
#include "meshing/heightfield.h"
#include "meshing/polyhedron.h"
#include "meshing/raster.h"

namespace sightline::fractals {

enum class TerrainMethod { diamond_square, noise };

// A fractional Brownian terrain as `sightline fractal terrain` makes it: N x N
// samples by diamond-square (N = 2^k + 1) or by octaves of gradient noise over
// `window` (any N), laid over [-Sx, Sx] x [-Sy, Sy] (noise: over the window,
// scaled likewise) with heights times Sz.
struct TerrainOptions {
  int size = 257;
  TerrainMethod method = TerrainMethod::diamond_square;
  FbmOptions fbm;
  glm::dvec3 scale{1.0, 1.0, 1.0};
  std::optional<Window> window;  // noise only; default [-1, 1]^2
  double frequency = 0.5;        // noise: octave 0 cycles per unit
  int octaves = 0;               // noise: 0 for as many as the samples resolve
  bool quads = false;            // one quad per cell instead of two triangles
};

// The heights and where they lie. Throws core::InputError naming the option
// (by its command-line name: "--size", "--hurst", ...) for values out of
// range: a size outside 2..65536 (diamond-square: not 2^k + 1), a window
// without the noise method, fBm options as check_fbm_options refuses them.
struct TerrainHeights {
  meshing::Raster heights;  // unscaled
  meshing::HeightfieldMeshOptions placement;
};
TerrainHeights terrain_heights(const TerrainOptions& options);

// The terrain's mesh, refused before any work when it would exceed the memory
// budget (core::check_memory, naming `what`). Throws as terrain_heights does.
meshing::Polyhedron terrain_mesh(const TerrainOptions& options, const std::string& what);

// What is made of a terrain: its mesh, or only its heightfield image.
enum class TerrainOutput { mesh, heightfield };

// Checks the options and the memory the output of them would take, before
// any work.
void check_terrain(const TerrainOptions& options, const std::string& what, TerrainOutput output);

}  // namespace sightline::fractals
