#include "scene/curve_file.h"
#include "scene/documents.h"

#include <cmath>
#include <set>

#include "core/input_error.h"
#include "core/input_file.h"
#include "curves/catmull_rom.h"
#include "curves/cubic_interpolation.h"
#include "curves/knot_vector.h"
#include "scene/json_fields.h"

namespace sightline::scene {

using core::InputError;

namespace {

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

template <glm::length_t N>
AnyCurve build(const json& curve, const std::string& type, std::vector<glm::dvec3>& data) {
  const auto points = points_of<N>(curve["points"]);
  std::vector<double> weights;
  if (curve.contains("weights")) {
    if (type != "bezier" && type != "bspline") {
      throw core::InputError("weights: a " + type + " curve takes no weights");
    }
    weights = numbers(curve["weights"], "weights");
  }
  if (type == "bezier") {
    if (curve.contains("knots")) throw core::InputError("knots: a Bezier curve takes no knots");
    if (curve.contains("order") || curve.contains("degree")) {
      const int d = order_of(curve, "order", "degree", 0);
      if (d != static_cast<int>(points.size())) {
        throw core::InputError("degree: a Bezier curve with " + std::to_string(points.size()) +
                               " control points has degree " + std::to_string(points.size() - 1) +
                               " (order " + std::to_string(points.size()) + "), but degree " +
                               std::to_string(d - 1) + " is given");
      }
    }
    if (points.size() < 2) {
      throw core::InputError("points: " + std::to_string(points.size()) +
                             " control points given; a Bezier curve needs at least 2");
    }
    if (points.size() > kMaxDegree + 1) {
      throw core::InputError("points: " + std::to_string(points.size()) +
                             " control points make a Bezier curve of degree " +
                             std::to_string(points.size() - 1) +
                             "; sightline evaluates degrees up to " + std::to_string(kMaxDegree) +
                             " (use a B-spline for long polygons)");
    }
    return curves::BezierCurve<N>(points, weights);
  }
  if (type == "bspline") {
    const int count = static_cast<int>(points.size());
    if (count < 2) {
      throw core::InputError("points: " + std::to_string(count) +
                             " control points given; a B-spline needs at least 2");
    }
    const int order = order_of(curve, "order", "degree", std::min(4, count));
    return curves::BSplineCurve<N>(
        points, knot_vector(curve.contains("knots") ? curve["knots"] : json(), count, order),
        weights);
  }
  if (curve.contains("order") || curve.contains("degree") || curve.contains("knots")) {
    throw core::InputError(
        "a " + type + " curve is cubic with its own knots; it takes no order, degree or knots");
  }
  for (const auto& p : points) {
    glm::dvec3 q(0.0);
    for (glm::length_t c = 0; c < N; ++c) q[c] = p[c];
    data.push_back(q);
  }
  if (type == "catmull-rom") {
    if (curve.contains("parametrization"))
      throw core::InputError("parametrization: a catmull-rom curve is uniform");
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
      throw core::InputError("parametrization is " +
                             (p.is_string() ? "\"" + value + "\"" : kind_of(p)) +
                             "; expected \"chord-length\", \"centripetal\" or \"uniform\"");
    }
  }
  return curves::interpolate_cubic<N>(points, parametrization);
}

CurveEntry parse_curve(const json& curve, std::size_t index) {
  static const std::set<std::string> known{"type",   "points", "weights",         "order",
                                           "degree", "knots",  "parametrization", "name"};
  if (!curve.is_object())
    throw core::InputError("the curve is " + kind_of(curve) + "; expected an object");
  for (const auto& [key, value] : curve.items()) {
    if (!known.count(key)) {
      throw core::InputError("unknown field \"" + key +
                             "\"; a curve has type, points, weights, order or degree, knots, "
                             "parametrization and name");
    }
  }
  struct {
    std::string name, type;
  } entry;
  if (!curve.contains("type"))
    throw core::InputError(
        "type is missing; expected \"bezier\", \"bspline\", \"catmull-rom\" or \"interpolating\"");
  const json& type = curve["type"];
  entry.type = type.is_string() ? type.get<std::string>() : "";
  if (entry.type != "bezier" && entry.type != "bspline" && entry.type != "catmull-rom" &&
      entry.type != "interpolating") {
    throw core::InputError(
        "type is " + (type.is_string() ? "\"" + entry.type + "\"" : kind_of(type)) +
        "; expected \"bezier\", \"bspline\", \"catmull-rom\" or \"interpolating\"");
  }
  entry.name = entry.type + " " + std::to_string(index + 1);
  if (curve.contains("name")) {
    if (!curve["name"].is_string())
      throw core::InputError("name is " + kind_of(curve["name"]) + "; expected a string");
    entry.name = curve["name"].get<std::string>();
  }
  if (!curve.contains("points"))
    throw core::InputError("points is missing; expected a list of [x, y] or [x, y, z]");
  const json& points = list(curve["points"], "points");
  if (points.empty()) throw core::InputError("points is empty; a curve needs control points");
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string field = "points[" + std::to_string(i) + "]";
    list(points[i], field);
    if (points[i].size() != 2 && points[i].size() != 3) {
      throw core::InputError(field + " has " + std::to_string(points[i].size()) +
                             " coordinates; expected 2 (x, y) or 3 (x, y, z)");
    }
    if (points[i].size() != points[0].size()) {
      throw core::InputError(field + " has " + std::to_string(points[i].size()) +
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

std::vector<CurveEntry> parse_curve_document(const json& document, std::string_view source) {
  std::vector<CurveEntry> entries;
  for_each_entry(document, "curves", source, [&](const json& curve, std::size_t i) {
    entries.push_back(parse_curve(curve, i));
  });
  return entries;
}

std::vector<CurveEntry> parse_curve_file(std::string_view text, std::string_view source) {
  return parse_curve_document(parse_json(text, source), source);
}

bool looks_like_curve_file(std::string_view text) {
  const json doc = json::parse(text, nullptr, false);
  if (doc.is_discarded()) return false;
  if (doc.is_object() && doc.contains("curves")) return true;
  const json* first = doc.is_array() && !doc.empty() ? &doc.front() : &doc;
  if (!first->is_object() || !first->contains("type") || !(*first)["type"].is_string())
    return false;
  const std::string type = (*first)["type"].get<std::string>();
  return type == "bezier" || type == "bspline" || type == "catmull-rom" || type == "interpolating";
}

std::vector<CurveEntry> read_curve_file(const std::filesystem::path& path) {
  return parse_curve_file(core::read_input_file(path, "curve"), path.string());
}

}  // namespace sightline::scene
