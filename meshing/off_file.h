#pragma once

#include <string_view>

#include "meshing/weld.h"

namespace sightline::meshing {

// An OFF file (also COFF, NOFF, CNOFF): counts checked against the bytes
// left, vertices, then faces. Throws core::InputError as parse_obj does.
FaceSoup parse_off(std::string_view bytes, std::string_view source);

}  // namespace sightline::meshing
