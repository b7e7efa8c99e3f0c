#pragma once

// The curve-file and surface-file readers on a parsed JSON document, for the
// scene-file reader, which finds such documents inline. Private to
// sightline_scene, like json_fields.h.

#include <string_view>
#include <vector>

#include "scene/curve_file.h"
#include "scene/json_fields.h"
#include "scene/surface_file.h"

namespace sightline::scene {

// As parse_curve_file and parse_surface_file, on the document: one object, a
// list of them, or {"curves": [...]} ({"surfaces": [...]}). Errors name `source`.
std::vector<CurveEntry> parse_curve_document(const json& document, std::string_view source);
std::vector<AnySurface> parse_surface_document(const json& document, std::string_view source);

}  // namespace sightline::scene
