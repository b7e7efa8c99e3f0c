// fuzz_gltf: the glTF reader (JSON or GLB), with no external files, then the
// model composed and drawn in a small view.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/input_error.h"
#include "scene/compose.h"
#include "scene/gltf_file.h"
#include "visibility/appel.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sightline;
  try {
    const scene::Scene s = scene::parse_gltf(
        std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.glb", "");
    const scene::PlacedScene placed = scene::place(s);
    // Instancing may multiply small meshes into many faces, which the memory
    // budget allows; the fuzzer keeps to small worlds to stay fast.
    std::size_t faces = 0;
    for (const auto& o : placed.objects) faces += o.mesh ? o.mesh->n_faces() : 0;
    if (faces > 200000) return 0;
    visibility::Camera camera;
    camera.width = 64;
    camera.height = 48;
    camera.target = placed.box.empty() ? glm::dvec3(0.0) : placed.box.center();
    const double reach = placed.box.empty() ? 1.0 : 1.0 + glm::length(placed.box.extent());
    camera.eye = camera.target + reach * glm::dvec3(4.0, -6.0, 3.0);
    if (!(glm::length(camera.eye - camera.target) < 1e200)) return 0;
    const visibility::View view = visibility::make_view(camera);
    const scene::Composition composed = scene::compose(placed, &view);
    (void)visibility::draw_appel(composed.world, view);
  } catch (const core::InputError&) {
  }
  return 0;
}
