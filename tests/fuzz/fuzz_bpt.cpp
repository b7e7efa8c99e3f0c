// fuzz_bpt: the Bezier patch reader, then a coarse tessellation of what it read.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/input_error.h"
#include "meshing/bezier_patch_file.h"
#include "meshing/tessellate_surface.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sightline;
  try {
    const auto patches = meshing::parse_bezier_patches(
        std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.bpt");
    meshing::TessellationOptions options;
    options.grid_u = options.grid_v = 2;
    (void)meshing::tessellate(patches, options);
  } catch (const core::InputError&) {
  }
  return 0;
}
