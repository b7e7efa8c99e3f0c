#include "apps/curve_file.h"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "curves/catmull_rom.h"
#include "curves/cubic_interpolation.h"
#include "curves/input_error.h"
#include "curves/knot_vector.h"
#include "meshing/input_file.h"

namespace sightline::apps {

using curves::InputError;
using nlohmann::json;

namespace {

// The highest degree sightline evaluates from a file: de Casteljau and de Boor
// cost O(degree^2) a point, and C(n, k) stays finite in doubles to n = 1029.
constexpr int kMaxDegree = 1000;

std::string kind_of(const json& value) {
  if (value.is_null()) return "null";
  if (value.is_boolean()) return "a boolean";
  if (value.is_number()) return "a number";
  if (value.is_string()) return "a string";
  if (value.is_array()) return "a list";
  return "an object";
}

double number(const json& value, const std::string& field) {
  if (!value.is_number()) {
    throw InputError(field + " is " + kind_of(value) + "; expected a number");
  }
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

const json& list(const json& value, const std::string& field) {
  if (!value.is_array()) throw InputError(field + " is " + kind_of(value) + "; expected a list");
  return value;
}

template <glm::length_t N>
std::vector<glm::vec<N, double>> points_of(const json& points) {
  std::vector<glm::vec<N, double>> result;
  for (std::size_t i = 0; i < points.size(); ++i) {
    glm::vec<N, double> p(0.0);
    for (glm::length_t c = 0; c < N; ++c) {
      p[c] = number(points[i][c], "points[" + std::to_string(i) + "][" + std::to_string(c) + "]");
    }
    result.push_back(p);
  }
  return result;
}

// The order from "order" or "degree" (both: they must agree); `fallback` if
// neither is given.
int order_of(const json& curve, int fallback) {
  const bool has_order = curve.contains("order");
  const bool has_degree = curve.contains("degree");
  if (has_order && has_degree) {
    const int d = integer(curve["order"], "order");
    const int p = integer(curve["degree"], "degree");
    if (d != p + 1) {
      throw InputError("order = " + std::to_string(d) + " and degree = " + std::to_string(p) +
                       " disagree; the order is the degree plus one");
    }
    return d;
  }
  if (has_order) return integer(curve["order"], "order");
  if (has_degree) {
    const int p = integer(curve["degree"], "degree");
    if (p < 1) {
      throw InputError("degree = " + std::to_string(p) +
                       " is below 1; the degree p = d-1 must satisfy 1 <= p <= n");
    }
    return p + 1;
  }
  return fallback;
}

template <glm::length_t N>
AnyCurve build(const json& curve, const std::string& type, std::vector<glm::dvec3>& data) {
  const auto points = points_of<N>(curve["points"]);
  std::vector<double> weights;
  if (curve.contains("weights")) {
    if (type != "bezier" && type != "bspline") {
      throw InputError("weights: a " + type + " curve takes no weights");
    }
    const json& w = list(curve["weights"], "weights");
    for (std::size_t i = 0; i < w.size(); ++i) {
      weights.push_back(number(w[i], "weights[" + std::to_string(i) + "]"));
    }
  }
  if (type == "bezier") {
    if (curve.contains("knots")) throw InputError("knots: a Bezier curve takes no knots");
    if (curve.contains("order") || curve.contains("degree")) {
      const int d = order_of(curve, 0);
      if (d != static_cast<int>(points.size())) {
        throw InputError("degree: a Bezier curve with " + std::to_string(points.size()) +
                         " control points has degree " + std::to_string(points.size() - 1) +
                         " (order " + std::to_string(points.size()) + "), but degree " +
                         std::to_string(d - 1) + " is given");
      }
    }
    if (points.size() < 2) {
      throw InputError("points: " + std::to_string(points.size()) +
                       " control points given; a Bezier curve needs at least 2");
    }
    if (points.size() > kMaxDegree + 1) {
      throw InputError("points: " + std::to_string(points.size()) +
                       " control points make a Bezier curve of degree " +
                       std::to_string(points.size() - 1) + "; sightline evaluates degrees up to " +
                       std::to_string(kMaxDegree) + " (use a B-spline for long polygons)");
    }
    return curves::BezierCurve<N>(points, weights);
  }
  if (type == "bspline") {
    const int count = static_cast<int>(points.size());
    if (count < 2) {
      throw InputError("points: " + std::to_string(count) +
                       " control points given; a B-spline needs at least 2");
    }
    const int order = order_of(curve, std::min(4, count));
    if (order > kMaxDegree + 1) {
      throw InputError("order: order d = " + std::to_string(order) + " (degree " +
                       std::to_string(order - 1) + ") exceeds the highest degree sightline " +
                       "evaluates, " + std::to_string(kMaxDegree));
    }
    const json knots = curve.contains("knots") ? curve["knots"] : json("open");
    {
      if (knots.is_string()) {
        const auto kind = knots.get<std::string>();
        if (kind == "open")
          return curves::BSplineCurve<N>(points, curves::KnotVector::open(count, order), weights);
        if (kind == "periodic") {
          return curves::BSplineCurve<N>(points, curves::KnotVector::periodic(count, order),
                                         weights);
        }
        throw InputError(
            "knots = \"" + kind +
            "\" is not a knot kind; expected \"periodic\", \"open\" or a list of numbers");
      }
      const json& k = list(knots, "knots");
      std::vector<double> values;
      for (std::size_t i = 0; i < k.size(); ++i)
        values.push_back(number(k[i], "knots[" + std::to_string(i) + "]"));
      return curves::BSplineCurve<N>(points, curves::KnotVector::nonuniform(values, count, order),
                                     weights);
    }
  }
  if (curve.contains("order") || curve.contains("degree") || curve.contains("knots")) {
    throw InputError("a " + type +
                     " curve is cubic with its own knots; it takes no order, degree or knots");
  }
  for (const auto& p : points) {
    glm::dvec3 q(0.0);
    for (glm::length_t c = 0; c < N; ++c) q[c] = p[c];
    data.push_back(q);
  }
  if (type == "catmull-rom") {
    if (curve.contains("parametrization"))
      throw InputError("parametrization: a catmull-rom curve is uniform");
    return curves::catmull_rom<N>(points);
  }
  auto parametrization = curves::Parametrization::chord_length;
  if (curve.contains("parametrization")) {
    const json& p = curve["parametrization"];
    const std::string value = p.is_string() ? p.get<std::string>() : "";
    if (value == "uniform")
      parametrization = curves::Parametrization::uniform;
    else if (value == "centripetal")
      parametrization = curves::Parametrization::centripetal;
    else if (value != "chord-length") {
      throw InputError("parametrization is " + (p.is_string() ? "\"" + value + "\"" : kind_of(p)) +
                       "; expected \"chord-length\", \"centripetal\" or \"uniform\"");
    }
  }
  return curves::interpolate_cubic<N>(points, parametrization);
}

CurveEntry parse_curve(const json& curve, std::size_t index) {
  static const std::set<std::string> known{"type",   "points", "weights",         "order",
                                           "degree", "knots",  "parametrization", "name"};
  if (!curve.is_object())
    throw InputError("the curve is " + kind_of(curve) + "; expected an object");
  for (const auto& [key, value] : curve.items()) {
    if (!known.count(key)) {
      throw InputError("unknown field \"" + key +
                       "\"; a curve has type, points, weights, order or degree, knots, "
                       "parametrization and name");
    }
  }
  struct {
    std::string name, type;
  } entry;
  if (!curve.contains("type"))
    throw InputError(
        "type is missing; expected \"bezier\", \"bspline\", \"catmull-rom\" or \"interpolating\"");
  const json& type = curve["type"];
  entry.type = type.is_string() ? type.get<std::string>() : "";
  if (entry.type != "bezier" && entry.type != "bspline" && entry.type != "catmull-rom" &&
      entry.type != "interpolating") {
    throw InputError("type is " + (type.is_string() ? "\"" + entry.type + "\"" : kind_of(type)) +
                     "; expected \"bezier\", \"bspline\", \"catmull-rom\" or \"interpolating\"");
  }
  entry.name = entry.type + " " + std::to_string(index + 1);
  if (curve.contains("name")) {
    if (!curve["name"].is_string())
      throw InputError("name is " + kind_of(curve["name"]) + "; expected a string");
    entry.name = curve["name"].get<std::string>();
  }
  if (!curve.contains("points"))
    throw InputError("points is missing; expected a list of [x, y] or [x, y, z]");
  const json& points = list(curve["points"], "points");
  if (points.empty()) throw InputError("points is empty; a curve needs control points");
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string field = "points[" + std::to_string(i) + "]";
    list(points[i], field);
    if (points[i].size() != 2 && points[i].size() != 3) {
      throw InputError(field + " has " + std::to_string(points[i].size()) +
                       " coordinates; expected 2 (x, y) or 3 (x, y, z)");
    }
    if (points[i].size() != points[0].size()) {
      throw InputError(field + " has " + std::to_string(points[i].size()) +
                       " coordinates but points[0] has " + std::to_string(points[0].size()) +
                       "; all points of a curve have one dimension");
    }
  }
  const int dimension = static_cast<int>(points[0].size());
  std::vector<glm::dvec3> data;
  AnyCurve built =
      dimension == 2 ? build<2>(curve, entry.type, data) : build<3>(curve, entry.type, data);
  return CurveEntry{entry.name, entry.type, dimension, std::move(built), std::move(data)};
}

}  // namespace

std::vector<CurveEntry> parse_curve_file(std::string_view text, std::string_view source) {
  json document;
  try {
    document = json::parse(text.begin(), text.end());
  } catch (const json::exception& error) {
    std::string message = error.what();
    auto colon = message.find("parse error");
    if (colon == std::string::npos)
      colon = message.find("] ") == std::string::npos ? colon : message.find("] ") + 2;
    throw InputError(std::string(source) + ": malformed JSON: " +
                     (colon == std::string::npos ? message : message.substr(colon)));
  }
  const json* list_of = nullptr;
  const std::string prefix = "curves";
  if (document.is_object() && document.contains("curves")) {
    if (document.size() != 1)
      throw InputError(std::string(source) + ": a file with \"curves\" holds nothing else");
    list_of = &document["curves"];
    if (!list_of->is_array())
      throw InputError(std::string(source) + ": curves is " + kind_of(*list_of) +
                       "; expected a list");
  } else if (document.is_array()) {
    list_of = &document;
  }
  std::vector<CurveEntry> entries;
  if (!list_of) {
    try {
      entries.push_back(parse_curve(document, 0));
    } catch (const InputError& error) {
      throw error.in(source);
    }
    return entries;
  }
  if (list_of->empty()) throw InputError(std::string(source) + ": the list of curves is empty");
  for (std::size_t i = 0; i < list_of->size(); ++i) {
    try {
      entries.push_back(parse_curve((*list_of)[i], i));
    } catch (const InputError& error) {
      throw error.in(std::string(source) + ": " + prefix + "[" + std::to_string(i) + "]");
    }
  }
  return entries;
}

std::vector<CurveEntry> read_curve_file(const std::filesystem::path& path) {
  return parse_curve_file(meshing::read_input_file(path, "curve"), path.string());
}

}  // namespace sightline::apps
