// fuzz_scene_json: the scene-file reader, then the scene placed, composed for
// a small view (culling) and drawn. Files the scene names are left out and
// generators kept small, so that a run reads nothing and stays fast.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <variant>

#include "core/input_error.h"
#include "scene/compose.h"
#include "scene/scene_file.h"
#include "tests/fuzz/fuzz_world.h"

namespace {

using namespace sightline;

void keep_small(std::vector<scene::Node>& nodes) {
  std::erase_if(nodes, [](const scene::Node& n) {
    return std::holds_alternative<scene::MeshFile>(n.content) ||
           std::holds_alternative<scene::GltfFile>(n.content) ||
           std::holds_alternative<scene::Heightfield>(n.content) ||
           (std::holds_alternative<scene::Surfaces>(n.content) &&
            !std::get<scene::Surfaces>(n.content).file.empty()) ||
           (std::holds_alternative<scene::Curves>(n.content) &&
            !std::get<scene::Curves>(n.content).file.empty());
  });
  for (scene::Node& n : nodes) {
    auto coarse = [](meshing::TessellationOptions& t) {
      t.grid_u = std::min(t.grid_u, 3);
      t.grid_v = std::min(t.grid_v, 3);
      t.tolerance = 0.0;
      t.iso_u = std::min(t.iso_u, 3);
      t.iso_v = std::min(t.iso_v, 3);
    };
    if (auto* t = std::get_if<scene::Teapot>(&n.content)) coarse(t->tessellation);
    if (auto* s = std::get_if<scene::Surfaces>(&n.content)) coarse(s->tessellation);
    if (auto* t = std::get_if<scene::Terrain>(&n.content))
      t->options.size = std::min(t->options.size, 17);
    if (auto* t = std::get_if<scene::Tree>(&n.content))
      t->options.depth = std::min(t->options.depth, 2);
    if (auto* t = std::get_if<scene::SierpinskiTetrahedron>(&n.content))
      t->depth = std::min(t->depth, 2);
    if (auto* t = std::get_if<scene::SierpinskiGasket>(&n.content))
      t->depth = std::min(t->depth, 2);
    if (auto* t = std::get_if<scene::Snowflake>(&n.content)) t->depth = std::min(t->depth, 2);
    if (auto* g = std::get_if<scene::Group>(&n.content)) keep_small(g->children);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    scene::Scene s = scene::parse_scene_file(
        std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.json", "/nonexistent");
    keep_small(s.objects);
    const scene::PlacedScene placed = scene::place(s, "fuzz.json");
    fuzz::draw_small_world(placed);
  } catch (const core::InputError&) {
  }
  return 0;
}
