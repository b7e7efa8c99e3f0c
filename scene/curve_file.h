#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <glm/glm.hpp>

#include "curves/bezier_curve.h"
#include "curves/bspline_curve.h"

namespace sightline::scene {

using AnyCurve = std::variant<curves::BezierCurve2, curves::BezierCurve3, curves::BSplineCurve2,
                              curves::BSplineCurve3>;

// One curve of a curve file. Catmull-Rom and interpolating curves are held as
// the B-splines they are; `data_points` keeps the points they pass through.
struct CurveEntry {
  std::string name;
  std::string type;  // "bezier", "bspline", "catmull-rom", "interpolating"
  int dimension = 2;
  AnyCurve curve;
  std::vector<glm::dvec3> data_points;  // interpolating types only (z = 0 in 2D)
};

// Parses a curve file (JSON; see README.md, "Curve files"): one curve object,
// a list of them, or {"curves": [...]}. `source` names the file in errors.
// Throws core::InputError naming the source, the field and the rule, e.g.
// "a.json: curves[1].knots[4] = 0.5 is less than knots[3] = 1; ...".
std::vector<CurveEntry> parse_curve_file(std::string_view text, std::string_view source);

// Whether JSON text is meant as a curve file rather than a surface file: a
// {"curves": ...} object, or a curve object (or a list starting with one)
// whose type is a curve type. Malformed text is not (the surface reader then
// names the problem).
bool looks_like_curve_file(std::string_view text);

// Reads and parses a curve file; throws core::InputError if it cannot be read.
std::vector<CurveEntry> read_curve_file(const std::filesystem::path& path);

}  // namespace sightline::scene
