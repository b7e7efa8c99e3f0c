#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/input_error.h"
#include "meshing/mesh_file.h"
#include "meshing/mesh_stats.h"

namespace sightline::fuzz {

// One input through the guarded mesh loading the program runs (parse, check,
// weld, build the OpenMesh polyhedron), then its statistics. Bad input must
// end in core::InputError; anything else (a crash, a sanitizer report, a hang, an
// allocation beyond the limit) is a bug.
inline int load_mesh(const std::uint8_t* data, std::size_t size, meshing::MeshFormat format) {
  try {
    const auto mesh = meshing::mesh_from_bytes(
        std::string_view(reinterpret_cast<const char*>(data), size), format, "fuzz");
    (void)meshing::mesh_stats(mesh);
  } catch (const core::InputError&) {
  }
  return 0;
}

}  // namespace sightline::fuzz
