// fuzz_surface_json: the surface-file reader, then a coarse tessellation.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/input_error.h"
#include "meshing/tessellate_surface.h"
#include "scene/surface_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sightline;
  try {
    const auto surfaces = scene::parse_surface_file(
        std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.json");
    meshing::TessellationOptions options;
    options.grid_u = options.grid_v = 2;
    for (const auto& surface : surfaces) {
      if (const auto* patch = std::get_if<curves::BezierPatch>(&surface)) {
        (void)meshing::tessellate(std::span<const curves::BezierPatch>(patch, 1), options);
      } else {
        (void)meshing::tessellate(std::get<curves::BSplineSurface>(surface), options);
      }
    }
  } catch (const core::InputError&) {
  }
  return 0;
}
