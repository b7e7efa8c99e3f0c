#pragma once

#include <filesystem>
#include <string_view>
#include <variant>
#include <vector>

#include "curves/bezier_patch.h"
#include "curves/bspline_surface.h"

namespace sightline::scene {

// One surface of a surface file: Bezier patches are kept as patches (a file's
// patches tessellate together, welded at shared boundaries); B-spline
// surfaces, revolutions and extrusions are all B-spline surfaces.
using AnySurface = std::variant<curves::BezierPatch, curves::BSplineSurface>;

// Parses a surface file (JSON; see README.md, "Surface files"): one surface
// object, a list, or {"surfaces": [...]}. Throws core::InputError naming the
// source, the field and the rule.
std::vector<AnySurface> parse_surface_file(std::string_view text, std::string_view source);
std::vector<AnySurface> read_surface_file(const std::filesystem::path& path);

}  // namespace sightline::scene
