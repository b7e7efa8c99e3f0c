// fuzz_gltf: the glTF reader (JSON or GLB), with no external files, then the
// model composed and drawn in a small view.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/input_error.h"
#include "scene/compose.h"
#include "scene/gltf_file.h"
#include "tests/fuzz/fuzz_world.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sightline;
  try {
    const scene::Scene s = scene::parse_gltf(
        std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.glb", "");
    const scene::PlacedScene placed = scene::place(s);
    fuzz::draw_small_world(placed);
  } catch (const core::InputError&) {
  }
  return 0;
}
