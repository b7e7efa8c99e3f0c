#pragma once

#include <string_view>

#include "meshing/weld.h"

namespace sightline::meshing {

// A PLY file, ascii or binary of either byte order, with any property
// types: the vertex element's x y z and the face element's index lists.
// Throws core::InputError naming the line (or byte) and the rule.
FaceSoup parse_ply(std::string_view bytes, std::string_view source);

}  // namespace sightline::meshing
