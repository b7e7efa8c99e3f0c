#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/input_error.h"
#include "meshing/heightfield.h"
#include "meshing/mesh_stats.h"
#include "meshing/raster.h"

namespace sightline::fuzz {

// One image through the guarded reading the program runs on a heightfield
// INPUT (decode with the header checked first, heights checked), then, for a
// small one, its terrain mesh. Bad input must end in core::InputError.
inline int load_heightfield(const std::uint8_t* data, std::size_t size,
                            std::string_view extension) {
  try {
    const auto file = meshing::raster_from_bytes(
        std::string_view(reinterpret_cast<const char*>(data), size), extension, "fuzz");
    const auto heights = meshing::heightfield_from_raster(file, "fuzz");
    if (heights.width <= 256 && heights.height <= 256)
      (void)meshing::mesh_stats(meshing::heightfield_mesh(heights));
  } catch (const core::InputError&) {
  }
  return 0;
}

}  // namespace sightline::fuzz
