#include "apps/surface_file.h"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "apps/curve_file.h"
#include "curves/extrusion.h"
#include "curves/input_error.h"
#include "curves/revolution.h"
#include "meshing/input_file.h"

namespace sightline::apps {

using curves::InputError;
using nlohmann::json;

namespace {

double number(const json& value, const std::string& field) {
  if (!value.is_number()) throw InputError(field + " is not a number");
  const double v = value.get<double>();
  if (!std::isfinite(v))
    throw InputError(field + " = " + curves::format_number(v) + " is not finite");
  return v;
}

int integer(const json& value, const std::string& field) {
  const double v = number(value, field);
  if (v != std::floor(v)) {
    throw InputError(field + " = " + curves::format_number(v) + " is not a whole number");
  }
  if (std::abs(v) > 1e6) {
    throw InputError(field + " = " + curves::format_number(v) + " is out of range");
  }
  return static_cast<int>(v);
}

glm::dvec3 vector3(const json& value, const std::string& field) {
  if (!value.is_array() || value.size() != 3) throw InputError(field + " must be a list [x, y, z]");
  return {number(value[0], field + "[0]"), number(value[1], field + "[1]"),
          number(value[2], field + "[2]")};
}

std::vector<glm::dvec3> points_of(const json& surface) {
  if (!surface.contains("points") || !surface["points"].is_array()) {
    throw InputError("points is missing; expected a list of [x, y, z], row by row");
  }
  std::vector<glm::dvec3> points;
  for (std::size_t i = 0; i < surface["points"].size(); ++i) {
    points.push_back(vector3(surface["points"][i], "points[" + std::to_string(i) + "]"));
  }
  return points;
}

std::vector<double> weights_of(const json& surface) {
  std::vector<double> weights;
  if (!surface.contains("weights")) return weights;
  if (!surface["weights"].is_array()) throw InputError("weights must be a list of numbers");
  for (std::size_t i = 0; i < surface["weights"].size(); ++i) {
    weights.push_back(number(surface["weights"][i], "weights[" + std::to_string(i) + "]"));
  }
  return weights;
}

// "order_u" or "degree_u" (as "order" or "degree" in curve files).
int order_of(const json& s, const std::string& axis) {
  const std::string order = "order_" + axis, degree = "degree_" + axis;
  if (s.contains(order) && s.contains(degree)) {
    const int d = integer(s[order], order), p = integer(s[degree], degree);
    if (d != p + 1) {
      throw InputError(order + " = " + std::to_string(d) + " and " + degree + " = " +
                       std::to_string(p) + " disagree; the order is the degree plus one");
    }
    return d;
  }
  if (s.contains(order)) return integer(s[order], order);
  if (s.contains(degree)) return integer(s[degree], degree) + 1;
  throw InputError(order + " (or " + degree + ") is missing");
}

curves::KnotVector knots_of(const json& s, const std::string& axis, int count, int order) {
  const std::string field = "knots_" + axis;
  if (order > 1001)
    throw InputError("order_" + axis + " = " + std::to_string(order) +
                     " exceeds the highest degree sightline evaluates, 1000");
  const json knots = s.contains(field) ? s[field] : json("open");
  try {
    if (knots.is_string()) {
      if (knots == "open") return curves::KnotVector::open(count, order);
      if (knots == "periodic") return curves::KnotVector::periodic(count, order);
      throw InputError("= \"" + knots.get<std::string>() +
                       "\" is not a knot kind; expected \"periodic\", \"open\" or a list");
    }
    if (!knots.is_array()) throw InputError("must be \"open\", \"periodic\" or a list of numbers");
    std::vector<double> values;
    for (std::size_t i = 0; i < knots.size(); ++i)
      values.push_back(number(knots[i], "[" + std::to_string(i) + "]"));
    return curves::KnotVector::nonuniform(values, count, order);
  } catch (const InputError& error) {
    throw error.in(field);
  }
}

// A curve object of a surface (a profile, an extruded curve), read by the
// curve-file reader, as a 3D B-spline; 2D points (r, z) lie in the x-z plane.
curves::BSplineCurve3 curve_of(const json& value, const std::string& field,
                               std::string_view source) {
  const auto entries = parse_curve_file(value.dump(), std::string(source) + ": " + field);
  if (entries.size() != 1) throw InputError(field + " must be one curve");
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

AnySurface parse_surface(const json& s, std::string_view source, const std::string& path) {
  if (!s.is_object()) throw InputError("the surface is not an object");
  static const std::set<std::string> known{"type",     "name",     "points",  "weights", "degree_u",
                                           "degree_v", "order_u",  "order_v", "knots_u", "knots_v",
                                           "count_u",  "count_v",  "profile", "axis",    "origin",
                                           "curve",    "direction"};
  for (const auto& [key, value] : s.items()) {
    if (!known.count(key)) throw InputError("unknown field \"" + key + "\"");
  }
  const std::string type =
      s.contains("type") && s["type"].is_string() ? s["type"].get<std::string>() : "";
  if (type == "bezier-patch") {
    const int m = integer(s.value("degree_u", json()), "degree_u");
    const int n = integer(s.value("degree_v", json()), "degree_v");
    if (m > 64 || n > 64)
      throw InputError("degrees " + std::to_string(m) + " x " + std::to_string(n) + " exceed 64");
    return curves::BezierPatch(m, n, points_of(s), weights_of(s));
  }
  if (type == "bspline-surface") {
    const int cu = integer(s.value("count_u", json()), "count_u");
    const int cv = integer(s.value("count_v", json()), "count_v");
    if (cu < 2 || cv < 2) throw InputError("count_u and count_v must be at least 2");
    const int du = order_of(s, "u"), dv = order_of(s, "v");
    return curves::BSplineSurface(knots_of(s, "u", cu, du), knots_of(s, "v", cv, dv), points_of(s),
                                  weights_of(s));
  }
  if (type == "revolution") {
    if (!s.contains("profile"))
      throw InputError("profile is missing; a revolution turns a profile curve");
    const glm::dvec3 axis = s.contains("axis") ? vector3(s["axis"], "axis") : glm::dvec3(0, 0, 1);
    const glm::dvec3 origin =
        s.contains("origin") ? vector3(s["origin"], "origin") : glm::dvec3(0.0);
    return curves::revolve(curve_of(s["profile"], path + "profile", source), origin, axis);
  }
  if (type == "extrusion") {
    if (!s.contains("curve")) throw InputError("curve is missing; an extrusion sweeps a curve");
    if (!s.contains("direction")) throw InputError("direction is missing");
    return curves::extrude(curve_of(s["curve"], path + "curve", source),
                           vector3(s["direction"], "direction"));
  }
  throw InputError(
      "type is " + (type.empty() ? std::string("missing") : "\"" + type + "\"") +
      "; expected \"bezier-patch\", \"bspline-surface\", \"revolution\" or \"extrusion\"");
}

}  // namespace

std::vector<AnySurface> parse_surface_file(std::string_view text, std::string_view source) {
  json document;
  try {
    document = json::parse(text.begin(), text.end());
  } catch (const json::exception& error) {
    std::string message = error.what();
    const auto at = message.find("] ");
    throw InputError(std::string(source) + ": malformed JSON: " +
                     (at == std::string::npos ? message : message.substr(at + 2)));
  }
  const json* list = nullptr;
  if (document.is_object() && document.contains("surfaces"))
    list = &document["surfaces"];
  else if (document.is_array())
    list = &document;
  std::vector<AnySurface> surfaces;
  if (!list) {
    try {
      surfaces.push_back(parse_surface(document, source, ""));
    } catch (const InputError& error) {
      if (std::string_view(error.what()).substr(0, source.size()) == source) throw;
      throw error.in(source);
    }
    return surfaces;
  }
  if (!list->is_array() || list->empty())
    throw InputError(std::string(source) + ": surfaces must be a non-empty list");
  for (std::size_t i = 0; i < list->size(); ++i) {
    const std::string path = "surfaces[" + std::to_string(i) + "].";
    try {
      surfaces.push_back(parse_surface((*list)[i], source, path));
    } catch (const InputError& error) {
      if (std::string_view(error.what()).substr(0, source.size()) == source) throw;
      throw error.in(std::string(source) + ": surfaces[" + std::to_string(i) + "]");
    }
  }
  return surfaces;
}

std::vector<AnySurface> read_surface_file(const std::filesystem::path& path) {
  return parse_surface_file(meshing::read_input_file(path, "surface"), path.string());
}

}  // namespace sightline::apps
