#pragma once

#include <string_view>

#include "meshing/weld.h"

namespace sightline::meshing {

// An STL file, ascii or binary: one triangle a facet, each corner its own
// point (weld joins them). Throws core::InputError as the others do.
FaceSoup parse_stl(std::string_view bytes, std::string_view source);

}  // namespace sightline::meshing
