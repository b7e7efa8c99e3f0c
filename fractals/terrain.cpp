#include "fractals/terrain.h"

#include "core/input_error.h"
#include "core/memory_budget.h"

namespace sightline::fractals {

namespace {

using core::InputError;

// The levels k of a diamond-square grid of 2^k + 1 samples a side.
int diamond_square_levels(int size) {
  int levels = 0;
  while (levels < 30 && (1 << levels) + 1 < size) ++levels;
  if ((1 << levels) + 1 != size || levels < 1)
    throw core::InputError(
        "--size " + std::to_string(size) +
        ": diamond-square needs 2^k + 1 samples a side (such as 257, 513, 1025); "
        "--method noise takes any size");
  return levels;
}

}  // namespace

void check_terrain(const TerrainOptions& options, const std::string& what, TerrainOutput output) {
  check_fbm_options(options.fbm);
  if (options.size < 2 || options.size > meshing::kMaxRasterSide)
    throw core::InputError("--size " + std::to_string(options.size) +
                           " must be within 2..65536 samples");
  if (options.method == TerrainMethod::diamond_square) {
    diamond_square_levels(options.size);
    if (options.window) throw core::InputError("--window needs --method noise");
  }
  const double samples = double(options.size) * options.size;
  core::check_memory(what, output == TerrainOutput::mesh
                               ? meshing::mesh_bytes(samples, 2.0 * samples)
                               : 16.0 * samples);
}

TerrainHeights terrain_heights(const TerrainOptions& options) {
  TerrainHeights out;
  out.placement.quads = options.quads;
  out.placement.scale = options.scale;
  if (options.method == TerrainMethod::diamond_square) {
    if (options.window) throw core::InputError("--window needs --method noise");
    out.heights = diamond_square(diamond_square_levels(options.size), options.fbm);
    return out;
  }
  const NoiseOptions noise{options.fbm, options.frequency, options.octaves};
  const Window window = options.window.value_or(Window{});
  out.heights = fbm_noise_heightfield(noise, window, options.size, options.size);
  // The mesh lies over the window, in world units.
  out.placement.center = 0.5 * (window.lo + window.hi);
  out.placement.scale.x *= 0.5 * (window.hi.x - window.lo.x);
  out.placement.scale.y *= 0.5 * (window.hi.y - window.lo.y);
  return out;
}

meshing::Polyhedron terrain_mesh(const TerrainOptions& options, const std::string& what) {
  check_terrain(options, what, TerrainOutput::mesh);
  const TerrainHeights t = terrain_heights(options);
  return meshing::heightfield_mesh(t.heights, t.placement);
}

}  // namespace sightline::fractals
