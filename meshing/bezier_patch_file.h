#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "curves/bezier_patch.h"

namespace sightline::meshing {

// Reads the classic Bezier patch text format (.bpt): the number of patches on
// the first line, then for each patch a line with its degrees in u and v and
// (m+1)(n+1) lines of one control point "x y z" each, row by row (i along u).
// Blank lines are skipped. Throws core::InputError naming the source and the
// line ("teapot.bpt:7: expected 3 numbers x y z, found 2"); counts are checked
// against what the text can hold before anything is allocated.
std::vector<curves::BezierPatch> parse_bezier_patches(std::string_view text,
                                                      std::string_view source);
std::vector<curves::BezierPatch> read_bezier_patches(const std::filesystem::path& path);

// The patches in the same format, with 17 significant digits.
std::string format_bezier_patches(std::span<const curves::BezierPatch> patches);

}  // namespace sightline::meshing
