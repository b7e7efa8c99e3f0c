#pragma once

#include <string_view>

#include "meshing/weld.h"

namespace sightline::meshing {

// An OBJ file's faces over its points: v lines (x y z, optionally w or an
// RGB colour), f lines with 1-based or negative indices, their texture and
// normal parts checked against the vt and vn lines before them. Throws
// core::InputError naming the source, the line and the rule.
FaceSoup parse_obj(std::string_view bytes, std::string_view source);

}  // namespace sightline::meshing
