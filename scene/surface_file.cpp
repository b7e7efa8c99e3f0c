#include "scene/surface_file.h"
#include "scene/documents.h"

#include <cmath>
#include <set>

#include "core/input_error.h"
#include "core/input_file.h"
#include "curves/extrusion.h"
#include "curves/revolution.h"
#include "scene/curve_file.h"
#include "scene/json_fields.h"

namespace sightline::scene {

using core::InputError;

namespace {

glm::dvec3 vector3(const json& value, const std::string& field) {
  if (!value.is_array() || value.size() != 3)
    throw core::InputError(field + " must be a list [x, y, z]");
  return {number(value[0], field + "[0]"), number(value[1], field + "[1]"),
          number(value[2], field + "[2]")};
}

std::vector<glm::dvec3> points_of(const json& surface) {
  if (!surface.contains("points") || !surface["points"].is_array()) {
    throw core::InputError("points is missing; expected a list of [x, y, z], row by row");
  }
  std::vector<glm::dvec3> points;
  for (std::size_t i = 0; i < surface["points"].size(); ++i) {
    points.push_back(vector3(surface["points"][i], "points[" + std::to_string(i) + "]"));
  }
  return points;
}

std::vector<double> weights_of(const json& surface) {
  if (!surface.contains("weights")) return {};
  return numbers(surface["weights"], "weights");
}

// The knot vector of one direction ("u" or "v"): order_u or degree_u, and
// knots_u as in curve files.
curves::KnotVector knots_of(const json& s, const std::string& axis, int count) {
  const int order = order_of(s, "order_" + axis, "degree_" + axis, std::nullopt);
  const std::string field = "knots_" + axis;
  try {
    return knot_vector(s.contains(field) ? s[field] : json(), count, order);
  } catch (const core::InputError& error) {
    throw error.in(field);
  }
}

// A curve object of a surface (a profile, an extruded curve), read by the
// curve-file reader, as a 3D B-spline; 2D points (r, z) lie in the x-z plane.
curves::BSplineCurve3 curve_of(const json& value, const std::string& field) {
  const auto entries = parse_curve_file(value.dump(), field);
  if (entries.size() != 1) throw core::InputError(field + " must be one curve");
  return std::visit(
      [](const auto& c) -> curves::BSplineCurve3 {
        const auto b = [&c] {
          if constexpr (requires { c.knots(); })
            return c;
          else
            return curves::to_bspline(c);
        }();
        std::vector<glm::dvec3> points;
        for (const auto& p : b.points()) {
          if constexpr (std::decay_t<decltype(p)>::length() == 2)
            points.emplace_back(p[0], 0.0, p[1]);
          else
            points.emplace_back(p[0], p[1], p[2]);
        }
        return curves::BSplineCurve3(points, b.knots(), {b.weights().begin(), b.weights().end()});
      },
      entries[0].curve);
}

AnySurface parse_surface(const json& s) {
  if (!s.is_object()) throw core::InputError("the surface is not an object");
  static const std::set<std::string> known{"type",     "name",     "points",  "weights", "degree_u",
                                           "degree_v", "order_u",  "order_v", "knots_u", "knots_v",
                                           "count_u",  "count_v",  "profile", "axis",    "origin",
                                           "curve",    "direction"};
  for (const auto& [key, value] : s.items()) {
    if (!known.count(key)) throw core::InputError("unknown field \"" + key + "\"");
  }
  const std::string type =
      s.contains("type") && s["type"].is_string() ? s["type"].get<std::string>() : "";
  if (type == "bezier-patch") {
    const int m = integer(s.value("degree_u", json()), "degree_u");
    const int n = integer(s.value("degree_v", json()), "degree_v");
    if (m > 64 || n > 64)
      throw core::InputError("degrees " + std::to_string(m) + " x " + std::to_string(n) +
                             " exceed 64");
    return curves::BezierPatch(m, n, points_of(s), weights_of(s));
  }
  if (type == "bspline-surface") {
    const int cu = integer(s.value("count_u", json()), "count_u");
    const int cv = integer(s.value("count_v", json()), "count_v");
    if (cu < 2 || cv < 2) throw core::InputError("count_u and count_v must be at least 2");
    return curves::BSplineSurface(knots_of(s, "u", cu), knots_of(s, "v", cv), points_of(s),
                                  weights_of(s));
  }
  if (type == "revolution") {
    if (!s.contains("profile"))
      throw core::InputError("profile is missing; a revolution turns a profile curve");
    const glm::dvec3 axis = s.contains("axis") ? vector3(s["axis"], "axis") : glm::dvec3(0, 0, 1);
    const glm::dvec3 origin =
        s.contains("origin") ? vector3(s["origin"], "origin") : glm::dvec3(0.0);
    return curves::revolve(curve_of(s["profile"], "profile"), origin, axis);
  }
  if (type == "extrusion") {
    if (!s.contains("curve"))
      throw core::InputError("curve is missing; an extrusion sweeps a curve");
    if (!s.contains("direction")) throw core::InputError("direction is missing");
    return curves::extrude(curve_of(s["curve"], "curve"), vector3(s["direction"], "direction"));
  }
  throw core::InputError(
      "type is " + (type.empty() ? std::string("missing") : "\"" + type + "\"") +
      "; expected \"bezier-patch\", \"bspline-surface\", \"revolution\" or \"extrusion\"");
}

}  // namespace

std::vector<AnySurface> parse_surface_document(const json& document, std::string_view source) {
  std::vector<AnySurface> surfaces;
  for_each_entry(document, "surfaces", source, [&](const json& surface, std::size_t) {
    surfaces.push_back(parse_surface(surface));
  });
  return surfaces;
}

std::vector<AnySurface> parse_surface_file(std::string_view text, std::string_view source) {
  return parse_surface_document(parse_json(text, source), source);
}

std::vector<AnySurface> read_surface_file(const std::filesystem::path& path) {
  return parse_surface_file(core::read_input_file(path, "surface"), path.string());
}

}  // namespace sightline::scene
