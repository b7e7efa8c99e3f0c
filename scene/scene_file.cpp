// The scene-file reader: JSON into the scene model, every value checked and
// every error located by its JSON path ("objects[1].transform[2].rotate").
#include "scene/scene_file.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "core/input_error.h"
#include "core/input_file.h"
#include "meshing/bezier_patch_file.h"
#include "meshing/mesh_file.h"
#include "meshing/raster.h"
#include "scene/documents.h"
#include "scene/gltf_file.h"
#include "scene/json_fields.h"
#include "visibility/camera.h"
#include "visibility/hidden_line_svg.h"
#include "visibility/render.h"
#include "visibility/solvers.h"
#include "visibility/visible_line_algorithms.h"

namespace sightline::scene {

namespace {

using core::format_number;
using core::InputError;

// The content keys of an object, in the order the README lists them.
constexpr std::string_view kContentKeys[] = {
    "mesh",       "gltf",      "teapot",      "surface", "curves",
    "polylines",  "terrain",   "heightfield", "tree",    "sierpinski-tetrahedron",
    "sierpinski", "snowflake", "group"};

// Levenshtein distance, for suggesting the key that was meant.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string in_quotes(std::string_view s) {
  return "\"" + std::string(s) + "\"";
}

std::string join(const std::vector<std::string_view>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + std::string(names[i]);
  return out;
}

// The fields of one JSON object at `path`: refuses anything but an object and
// any key not in `known`, naming the nearest known key.
class Fields {
 public:
  Fields(const json& value, std::string path, std::vector<std::string_view> known)
      : value_(value), path_(std::move(path)), known_(std::move(known)) {
    if (!value.is_object())
      throw core::InputError((path_.empty() ? std::string("the scene") : path_) + " is " +
                             kind_of(value) + "; expected an object");
    for (const auto& [key, _] : value.items()) {
      if (std::find(known_.begin(), known_.end(), key) != known_.end()) continue;
      std::string_view best;
      std::size_t best_distance = 1000;
      for (std::string_view k : known_) {
        const std::size_t d = edit_distance(key, k);
        if (d < best_distance) {
          best = k;
          best_distance = d;
        }
      }
      const bool close = best_distance <= std::max<std::size_t>(2, key.size() / 3);
      throw core::InputError(
          at(key) + ": unknown key" +
          (close ? "; did you mean " + in_quotes(best) + "?" : "; expected " + join(known_)));
    }
  }
  bool has(std::string_view key) const { return value_.contains(key); }
  const json& operator[](std::string_view key) const { return value_[std::string(key)]; }
  std::string at(std::string_view key) const {
    return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  }
  const std::string& path() const { return path_; }

 private:
  const json& value_;
  std::string path_;
  std::vector<std::string_view> known_;
};

std::string indexed(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

// Errors from the shared field readers name the field they were given; those
// are already the full JSON path here.
double finite(const json& v, const std::string& path) {
  return number(v, path);
}

double in_range(const json& v, const std::string& path, double lo, double hi, bool open_lo,
                const std::string& rule) {
  const double x = finite(v, path);
  if (x < lo || x > hi || (open_lo && x == lo))
    throw core::InputError(path + " = " + core::format_number(x) + ": " + rule);
  return x;
}

glm::dvec3 vec3(const json& v, const std::string& path) {
  const auto n = numbers(v, path);
  if (n.size() != 3)
    throw core::InputError(path + ": expected [x, y, z], got " + std::to_string(n.size()) +
                           " numbers");
  return {n[0], n[1], n[2]};
}

// A colour: a grey level or [r, g, b], none negative.
glm::dvec3 colour(const json& v, const std::string& path) {
  glm::dvec3 c;
  if (v.is_number()) {
    c = glm::dvec3(finite(v, path));
  } else {
    const auto n = numbers(v, path);
    if (n.size() != 3)
      throw core::InputError(path + ": expected a grey level or [r, g, b], got " +
                             std::to_string(n.size()) + " numbers");
    c = {n[0], n[1], n[2]};
  }
  if (glm::any(glm::lessThan(c, glm::dvec3(0.0))))
    throw core::InputError(path + ": colour values must not be negative");
  return c;
}

std::string text(const json& v, const std::string& path) {
  if (!v.is_string()) throw core::InputError(path + " is " + kind_of(v) + "; expected a string");
  return v.get<std::string>();
}

bool boolean(const json& v, const std::string& path) {
  if (!v.is_boolean())
    throw core::InputError(path + " is " + kind_of(v) + "; expected true or false");
  return v.get<bool>();
}

std::string choice(const json& v, const std::string& path,
                   std::initializer_list<std::string_view> allowed) {
  const std::string s = text(v, path);
  if (std::find(allowed.begin(), allowed.end(), s) == allowed.end())
    throw core::InputError(path + " = " + in_quotes(s) + ": expected " +
                           join(std::vector<std::string_view>(allowed)));
  return s;
}

int whole(const json& v, const std::string& path, int lo, int hi) {
  const int n = integer(v, path);
  if (n < lo || n > hi)
    throw core::InputError(path + " = " + std::to_string(n) + ": must be between " +
                           std::to_string(lo) + " and " + std::to_string(hi));
  return n;
}

// A path in the file, relative to the scene's folder.
std::filesystem::path file_path(const json& v, const std::string& path,
                                const std::filesystem::path& folder) {
  const std::string name = text(v, path);
  if (name.empty()) throw core::InputError(path + ": the file name is empty");
  return folder / std::filesystem::path(name);
}

// --- camera, lights, drawing -------------------------------------------------

visibility::CameraRequest parse_camera(const json& v) {
  const Fields f(v, "camera", {"eye", "target", "up", "fov", "ortho", "size"});
  visibility::CameraRequest c;
  if (f.has("eye")) c.eye = vec3(f["eye"], f.at("eye"));
  if (f.has("target")) c.target = vec3(f["target"], f.at("target"));
  if (f.has("up")) c.up = vec3(f["up"], f.at("up"));
  if (f.has("fov") && f.has("ortho"))
    throw core::InputError("camera: give fov (perspective) or ortho (orthographic), not both");
  if (f.has("fov"))
    c.fov = in_range(f["fov"], f.at("fov"), 0.0, 180.0, true,
                     "the field of view must lie strictly between 0 and 180 degrees");
  if (c.fov && *c.fov == 180.0)
    throw core::InputError(f.at("fov") +
                           " = 180: the field of view must lie strictly between 0 and 180 degrees");
  if (f.has("ortho")) {
    const double h = finite(f["ortho"], f.at("ortho"));
    if (!(h > 0.0))
      throw core::InputError(f.at("ortho") + " = " + core::format_number(h) +
                             ": the view height must be a positive number");
    c.ortho = h;
  }
  if (f.has("size")) {
    const json& s = list(f["size"], f.at("size"));
    if (s.size() != 2)
      throw core::InputError(f.at("size") + ": expected [width, height], got " +
                             std::to_string(s.size()) + " values");
    c.size = glm::ivec2(whole(s[0], indexed(f.at("size"), 0), 1, visibility::kMaxImageSide),
                        whole(s[1], indexed(f.at("size"), 1), 1, visibility::kMaxImageSide));
  }
  return c;
}

Lights parse_lights(const json& v) {
  const Fields f(v, "lights", {"ambient", "point", "sun", "shadows"});
  Lights lights;
  if (f.has("ambient")) lights.ambient = colour(f["ambient"], f.at("ambient"));
  if (f.has("shadows")) lights.shadows = boolean(f["shadows"], f.at("shadows"));
  if (f.has("point")) {
    const json& points = list(f["point"], f.at("point"));
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Fields p(points[i], indexed(f.at("point"), i), {"position", "color", "attenuation"});
      visibility::Light light;
      if (!p.has("position")) throw core::InputError(p.path() + ": position is missing");
      light.position = vec3(p["position"], p.at("position"));
      if (p.has("color")) light.intensity = colour(p["color"], p.at("color"));
      if (p.has("attenuation")) {
        const glm::dvec3 a = vec3(p["attenuation"], p.at("attenuation"));
        if (a.x < 0.0 || a.y < 0.0 || a.z < 0.0 || a.x + a.y + a.z <= 0.0)
          throw core::InputError(p.at("attenuation") +
                                 ": c1, c2, c3 must not be negative and not all zero");
        light.attenuation = a;
      }
      lights.lights.push_back(light);
    }
  }
  if (f.has("sun")) {
    const json& suns = list(f["sun"], f.at("sun"));
    for (std::size_t i = 0; i < suns.size(); ++i) {
      const Fields s(suns[i], indexed(f.at("sun"), i), {"direction", "color"});
      visibility::Light light;
      light.directional = true;
      if (!s.has("direction")) throw core::InputError(s.path() + ": direction is missing");
      light.direction = vec3(s["direction"], s.at("direction"));
      if (light.direction == glm::dvec3(0.0))
        throw core::InputError(s.at("direction") +
                               ": the direction toward the light must not be zero");
      if (s.has("color")) light.intensity = colour(s["color"], s.at("color"));
      lights.lights.push_back(light);
    }
  }
  return lights;
}

// {"spacing": px, "angles": [deg...], "levels": [tone...]} or true (the defaults).
visibility::HatchOptions parse_hatch(const json& v, const std::string& path) {
  visibility::HatchOptions h;
  if (v.is_boolean() && v.get<bool>()) return h;
  const Fields f(v, path, {"spacing", "angles", "levels"});
  if (f.has("spacing"))
    h.spacing = in_range(f["spacing"], f.at("spacing"), 0.1, 1000.0, false,
                         "the spacing must be between 0.1 and 1000 pixels");
  auto list_of = [&](std::string_view key, double lo, double hi, const std::string& rule) {
    const json& values = list(f[key], f.at(key));
    if (values.empty() || values.size() > 16)
      throw core::InputError(f.at(key) + ": expected 1 to 16 values, got " +
                             std::to_string(values.size()));
    std::vector<double> out;
    for (std::size_t i = 0; i < values.size(); ++i)
      out.push_back(in_range(values[i], indexed(f.at(key), i), lo, hi, false, rule));
    return out;
  };
  if (f.has("angles"))
    h.angles = list_of("angles", -360.0, 360.0, "the angle must be within 360 degrees");
  if (f.has("levels")) h.levels = list_of("levels", 0.0, 1e3, "the level must not be negative");
  if (h.angles.size() != h.levels.size())
    throw core::InputError(path + ": " + std::to_string(h.angles.size()) + " angles and " +
                           std::to_string(h.levels.size()) + " levels; give one level per angle");
  return h;
}

// The string at v, which must be the name of an entry of `table` (the
// solvers, the visible-line algorithms).
template <class Table>
std::string name_in(const json& v, const std::string& path, const Table& table) {
  const std::string name = text(v, path);
  std::vector<std::string_view> names;
  for (const auto& entry : table) {
    if (entry.name == name) return name;
    names.push_back(entry.name);
  }
  throw core::InputError(path + " = " + in_quotes(name) + ": expected " + join(names));
}

RenderOptions parse_render(const json& v) {
  const Fields f(v, "render", {"solver", "antialias", "sky", "haze"});
  RenderOptions r;
  if (f.has("solver"))
    r.solver = name_in(f["solver"], f.at("solver"), visibility::hidden_surface_solvers());
  if (f.has("antialias"))
    r.antialias = whole(f["antialias"], f.at("antialias"), 1, visibility::kMaxAntialias);
  if (f.has("sky")) {
    const json& sky = f["sky"];
    if (sky.is_boolean()) {
      if (sky.get<bool>()) r.sky = visibility::Sky{};
    } else {
      const Fields k(sky, f.at("sky"), {"horizon", "zenith"});
      visibility::Sky colours;
      if (k.has("horizon")) colours.horizon = colour(k["horizon"], k.at("horizon"));
      if (k.has("zenith")) colours.zenith = colour(k["zenith"], k.at("zenith"));
      r.sky = colours;
    }
  }
  if (f.has("haze"))
    r.haze = in_range(f["haze"], f.at("haze"), 0.0, 1e12, true, "must be positive (world units)");
  return r;
}

DrawingOptions parse_drawing(const json& v) {
  const Fields f(v, "drawing",
                 {"algorithm", "edges", "crease", "hidden", "halo", "stroke", "min-length", "page",
                  "margin", "intersections", "hatch"});
  DrawingOptions d;
  if (f.has("algorithm"))
    d.algorithm = name_in(f["algorithm"], f.at("algorithm"), visibility::visible_line_algorithms());
  if (f.has("edges")) d.all_edges = choice(f["edges"], f.at("edges"), {"feature", "all"}) == "all";
  if (f.has("intersections")) d.intersections = boolean(f["intersections"], f.at("intersections"));
  if (f.has("hatch")) d.hatch = parse_hatch(f["hatch"], f.at("hatch"));
  if (f.has("crease"))
    d.crease = in_range(f["crease"], f.at("crease"), 0.0, 180.0, false,
                        "the crease angle must be between 0 and 180 degrees");
  if (f.has("hidden"))
    d.hidden_dashed = choice(f["hidden"], f.at("hidden"), {"none", "dashed"}) == "dashed";
  if (f.has("halo"))
    d.halo = in_range(f["halo"], f.at("halo"), 0.0, 1000.0, false,
                      "the halo must be between 0 and 1000 pixels");
  if (f.has("stroke"))
    d.stroke = in_range(f["stroke"], f.at("stroke"), 0.0, 1000.0, false,
                        "the stroke width must be between 0 and 1000");
  if (f.has("min-length"))
    d.min_length = in_range(f["min-length"], f.at("min-length"), 0.0, 1e6, false,
                            "the shortest piece must be between 0 and 1000000 pixels");
  if (f.has("page")) {
    const std::string page = text(f["page"], f.at("page"));
    if (!visibility::page_size_mm(page))
      throw core::InputError(f.at("page") + " = " + in_quotes(page) +
                             ": expected a4, a3, a5, letter, legal or WxH in millimetres such as "
                             "300x200");
    d.page = page;
  }
  if (f.has("margin"))
    d.margin = in_range(f["margin"], f.at("margin"), 0.0, 1e4, false,
                        "the margin must be between 0 and 10000 millimetres");
  return d;
}

// --- objects -----------------------------------------------------------------

glm::dmat4 transform_step(const json& v, const std::string& path) {
  const Fields f(v, path, {"translate", "scale", "rotate", "matrix"});
  if (v.size() != 1)
    throw core::InputError(path + ": a step holds one of translate, scale, rotate or matrix; got " +
                           std::to_string(v.size()) + " keys");
  if (f.has("translate"))
    return glm::translate(glm::dmat4(1.0), vec3(f["translate"], f.at("translate")));
  if (f.has("scale")) {
    const std::string at = f.at("scale");
    glm::dvec3 s;
    if (f["scale"].is_number()) {
      s = glm::dvec3(finite(f["scale"], at));
    } else {
      const auto n = numbers(f["scale"], at);
      if (n.size() != 3)
        throw core::InputError(at + ": expected s or [sx, sy, sz], got " +
                               std::to_string(n.size()) + " numbers");
      s = {n[0], n[1], n[2]};
    }
    if (s.x == 0.0 || s.y == 0.0 || s.z == 0.0)
      throw core::InputError(
          at + ": a scale of 0 makes the transform singular (it flattens the object)");
    return glm::scale(glm::dmat4(1.0), s);
  }
  if (f.has("rotate")) {
    const std::string at = f.at("rotate");
    const auto n = numbers(f["rotate"], at);
    if (n.size() != 4)
      throw core::InputError(at + ": expected [ax, ay, az, degrees], got " +
                             std::to_string(n.size()) + " numbers");
    const glm::dvec3 axis(n[0], n[1], n[2]);
    if (axis == glm::dvec3(0.0))
      throw core::InputError(at + ": the axis must not be the zero vector");
    return glm::rotate(glm::dmat4(1.0), glm::radians(n[3]), glm::normalize(axis));
  }
  const std::string at = f.at("matrix");
  const auto n = numbers(f["matrix"], at);
  if (n.size() != 16)
    throw core::InputError(at + ": expected 16 numbers (a row-major 4x4 matrix), got " +
                           std::to_string(n.size()));
  if (n[12] != 0.0 || n[13] != 0.0 || n[14] != 0.0 || n[15] != 1.0)
    throw core::InputError(at + ": the last row must be 0 0 0 1 (an affine transform), got " +
                           core::format_number(n[12]) + " " + core::format_number(n[13]) + " " +
                           core::format_number(n[14]) + " " + core::format_number(n[15]));
  glm::dmat4 m(1.0);
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) m[col][row] = n[4 * row + col];  // GLM is column-major
  const double det = glm::determinant(glm::dmat3(m));
  if (!(std::abs(det) > 0.0) || !std::isfinite(det))
    throw core::InputError(at + ": the matrix is singular (determinant " +
                           core::format_number(det) + ")");
  return m;
}

glm::dmat4 parse_transform(const json& v, const std::string& path) {
  const json& steps = list(v, path);
  glm::dmat4 m(1.0);
  for (std::size_t i = 0; i < steps.size(); ++i)
    m = transform_step(steps[i], indexed(path, i)) * m;  // later steps apply after
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 3; ++r)
      if (!std::isfinite(m[c][r]))
        throw core::InputError(path + ": the steps together are not finite");
  const double det = glm::determinant(glm::dmat3(m));
  if (!(std::abs(det) > 0.0) || !std::isfinite(det))
    throw core::InputError(path + ": the steps together are singular (determinant " +
                           core::format_number(det) + ")");
  return m;
}

// The most stops a colour ramp may have.
constexpr std::size_t kMaxRampStops = 256;

// "terrain", or [[value, colour], ...] at increasing values; by "ramp_of".
visibility::ColourRamp parse_ramp(const json& v, const std::string& path, visibility::RampOf of) {
  if (v.is_string()) {
    if (text(v, path) != "terrain")
      throw core::InputError(path + " = \"" + v.get<std::string>() +
                             "\": unknown ramp; expected \"terrain\" or [[value, colour], ...]");
    if (of != visibility::RampOf::height)
      throw core::InputError(path +
                             ": the terrain ramp is by height; give \"ramp_of\": "
                             "\"height\" or stops of your own");
    return visibility::terrain_ramp();
  }
  const json& stops = list(v, path);
  if (stops.empty() || stops.size() > kMaxRampStops)
    throw core::InputError(path + ": " + std::to_string(stops.size()) + " stops; expected 1 to " +
                           std::to_string(kMaxRampStops) + " [value, colour] pairs or \"terrain\"");
  visibility::ColourRamp ramp;
  ramp.of = of;
  for (std::size_t i = 0; i < stops.size(); ++i) {
    const std::string at = indexed(path, i);
    const json& stop = list(stops[i], at);
    if (stop.size() != 2)
      throw core::InputError(at + ": expected [value, colour], got " + std::to_string(stop.size()) +
                             " elements");
    const double value = of == visibility::RampOf::slope
                             ? in_range(stop[0], indexed(at, 0), 0.0, 90.0, false,
                                        "a slope must lie in [0, 90] degrees")
                             : finite(stop[0], indexed(at, 0));
    if (i > 0 && !(value > ramp.stops.back().first))
      throw core::InputError(indexed(at, 0) + " = " + core::format_number(value) +
                             ": stops must be at increasing values (the one before is " +
                             core::format_number(ramp.stops.back().first) + ")");
    ramp.stops.emplace_back(value, colour(stop[1], indexed(at, 1)));
  }
  return ramp;
}

visibility::Material parse_material(const json& v, const std::string& path) {
  const Fields f(v, path, {"color", "ambient", "diffuse", "ramp", "ramp_of"});
  if (f.has("ramp_of") && !f.has("ramp"))
    throw core::InputError(f.at("ramp_of") + ": given without a \"ramp\"");
  const auto of =
      f.has("ramp_of") && choice(f["ramp_of"], f.at("ramp_of"), {"height", "slope"}) == "slope"
          ? visibility::RampOf::slope
          : visibility::RampOf::height;
  // With a ramp the colour multiplies the ramp's (white unless given).
  const glm::dvec3 c = f.has("color")  ? colour(f["color"], f.at("color"))
                       : f.has("ramp") ? glm::dvec3(1.0)
                                       : glm::dvec3(0.8);
  auto factor = [&](std::string_view key) {
    if (!f.has(key)) return 1.0;
    return in_range(f[key], f.at(key), 0.0, 1e6, false, "must not be negative");
  };
  visibility::Material m{factor("ambient") * c, factor("diffuse") * c, std::nullopt};
  if (f.has("ramp")) m.ramp = parse_ramp(f["ramp"], f.at("ramp"), of);
  return m;
}

visibility::ContourOptions parse_contours(const json& v, const std::string& path) {
  const Fields f(v, path, {"interval", "base"});
  if (!f.has("interval"))
    throw core::InputError(path + ": expected {\"interval\": h} with h > 0 (and \"base\")");
  visibility::ContourOptions c;
  c.interval =
      in_range(f["interval"], f.at("interval"), 0.0, 1e300, true, "the interval must be positive");
  if (f.has("base")) c.base = finite(f["base"], f.at("base"));
  return c;
}

// grid [u, v], tol or tol-px (with an optional angle), and iso [u, v], into
// `options`.
void parse_tessellation(const Fields& f, meshing::TessellationOptions& options) {
  if (int(f.has("grid")) + int(f.has("tol")) + int(f.has("tol-px")) > 1)
    throw core::InputError(f.path() + ": give one of grid, tol and tol-px");
  if (f.has("grid")) {
    const json& g = list(f["grid"], f.at("grid"));
    if (g.size() != 2)
      throw core::InputError(f.at("grid") + ": expected [u, v] cells per patch, got " +
                             std::to_string(g.size()) + " values");
    options.grid_u = whole(g[0], indexed(f.at("grid"), 0), 1, 1024);
    options.grid_v = whole(g[1], indexed(f.at("grid"), 1), 1, 1024);
  }
  if (f.has("tol")) {
    const double t = finite(f["tol"], f.at("tol"));
    if (!(t > 0.0))
      throw core::InputError(f.at("tol") + " = " + core::format_number(t) +
                             ": the chordal tolerance must be positive");
    options.tolerance = t;
  }
  if (f.has("tol-px"))
    options.image.pixels = in_range(f["tol-px"], f.at("tol-px"), 0.001, 100.0, false,
                                    "the tolerance must be between 0.001 and 100 pixels");
  if (f.has("iso")) {
    const json& g = list(f["iso"], f.at("iso"));
    if (g.size() != 2)
      throw core::InputError(f.at("iso") + ": expected [u, v] iso-parameter cells per patch, got " +
                             std::to_string(g.size()) + " values");
    options.iso_u = whole(g[0], indexed(f.at("iso"), 0), 1, meshing::kMaxIsoCells);
    options.iso_v = whole(g[1], indexed(f.at("iso"), 1), 1, meshing::kMaxIsoCells);
  }
  if (f.has("angle")) {
    if (!f.has("tol") && !f.has("tol-px"))
      throw core::InputError(f.at("angle") + ": needs tol or tol-px (adaptive tessellation)");
    options.max_angle = in_range(f["angle"], f.at("angle"), 1.0, 90.0, false,
                                 "the angle must be between 1 and 90 degrees");
  }
}

Teapot parse_teapot(const json& v, const std::string& path) {
  Teapot t;
  if (v.is_boolean() && v.get<bool>()) return t;
  parse_tessellation(Fields(v, path, {"grid", "tol", "tol-px", "angle", "iso"}), t.tessellation);
  return t;
}

Surfaces parse_surfaces(const json& v, const std::string& path, const std::filesystem::path& folder,
                        std::string_view source) {
  Surfaces s;
  auto read_file = [&](const json& name, const std::string& at) {
    s.file = file_path(name, at, folder);
    const std::string ext = core::lower_extension(s.file);
    if (ext != ".json" && ext != ".bpt")
      throw core::InputError(
          at + ": " + s.file.string() +
          " is not a surface file; expected a .json surface file or .bpt patches");
  };
  if (v.is_string()) {
    read_file(v, path);
    return s;
  }
  if (!v.is_object())
    throw core::InputError(path + " is " + kind_of(v) + "; expected a file name or an object");
  if (v.contains("file")) {
    const Fields f(v, path, {"file", "grid", "tol", "tol-px", "angle", "iso"});
    read_file(f["file"], f.at("file"));
    parse_tessellation(f, s.tessellation);
    return s;
  }
  // An inline surface (or {"surfaces": [...]}), with the tessellation keys beside it.
  json surface = v;
  json tessellation = json::object();
  for (const char* key : {"grid", "tol", "tol-px", "angle", "iso"})
    if (surface.contains(key)) {
      tessellation[key] = surface[key];
      surface.erase(key);
    }
  parse_tessellation(Fields(tessellation, path, {"grid", "tol", "tol-px", "angle", "iso"}),
                     s.tessellation);
  s.surfaces = parse_surface_document(surface, std::string(source) + ": " + path);
  return s;
}

Curves parse_curves(const json& v, const std::string& path, const std::filesystem::path& folder,
                    std::string_view source) {
  Curves c;
  if (v.is_string()) {
    c.file = file_path(v, path, folder);
    return c;
  }
  c.curves = parse_curve_document(v, std::string(source) + ": " + path);
  return c;
}

// A list of polylines, each a list of at least two points [x, y, z] (or
// [x, y] in the plane z = 0).
Polylines parse_polylines(const json& v, const std::string& path) {
  Polylines p;
  const json& lines = list(v, path);
  if (lines.empty()) throw core::InputError(path + ": the list holds no polylines");
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string at = path + "[" + std::to_string(i) + "]";
    const json& points = list(lines[i], at);
    if (points.size() < 2)
      throw core::InputError(at + ": a polyline needs at least 2 points, got " +
                             std::to_string(points.size()));
    auto& line = p.lines.emplace_back();
    line.reserve(points.size());
    for (std::size_t k = 0; k < points.size(); ++k) {
      const std::string where = at + "[" + std::to_string(k) + "]";
      const auto xyz = numbers(points[k], where);
      if (xyz.size() != 2 && xyz.size() != 3)
        throw core::InputError(where + ": expected [x, y, z] or [x, y], got " +
                               std::to_string(xyz.size()) + " numbers");
      line.push_back({xyz[0], xyz[1], xyz.size() == 3 ? xyz[2] : 0.0});
    }
  }
  return p;
}

fractals::TerrainOptions parse_terrain(const json& v, const std::string& path) {
  const Fields f(v, path,
                 {"size", "hurst", "seed", "method", "sigma", "scale", "window", "frequency",
                  "octaves", "quads"});
  fractals::TerrainOptions t;
  if (f.has("size")) t.size = whole(f["size"], f.at("size"), 2, meshing::kMaxRasterSide);
  if (f.has("hurst"))
    t.fbm.hurst = in_range(f["hurst"], f.at("hurst"), 0.0, 1.0, true,
                           "the Hurst exponent must lie strictly between 0 and 1");
  if (t.fbm.hurst == 1.0)
    throw core::InputError(f.at("hurst") +
                           " = 1: the Hurst exponent must lie strictly between 0 and 1");
  if (f.has("seed")) {
    const double seed = finite(f["seed"], f.at("seed"));
    if (seed < 0.0 || seed != std::floor(seed) || seed > 9007199254740992.0)
      throw core::InputError(f.at("seed") + " = " + core::format_number(seed) +
                             ": expected a whole number from 0 to 2^53");
    t.fbm.seed = static_cast<std::uint64_t>(seed);
  }
  if (f.has("method"))
    t.method = choice(f["method"], f.at("method"), {"diamond-square", "noise"}) == "noise"
                   ? fractals::TerrainMethod::noise
                   : fractals::TerrainMethod::diamond_square;
  if (f.has("sigma")) {
    t.fbm.sigma = finite(f["sigma"], f.at("sigma"));
    if (!(t.fbm.sigma > 0.0))
      throw core::InputError(f.at("sigma") + " = " + core::format_number(t.fbm.sigma) +
                             ": must be positive");
  }
  if (f.has("scale")) {
    t.scale = vec3(f["scale"], f.at("scale"));
    if (!(t.scale.x > 0.0 && t.scale.y > 0.0 && t.scale.z > 0.0))
      throw core::InputError(f.at("scale") + ": each of Sx, Sy, Sz must be positive");
  }
  if (f.has("window")) {
    const auto w = numbers(f["window"], f.at("window"));
    if (w.size() != 4)
      throw core::InputError(f.at("window") + ": expected [x0, y0, x1, y1], got " +
                             std::to_string(w.size()) + " numbers");
    if (t.method != fractals::TerrainMethod::noise)
      throw core::InputError(f.at("window") + ": needs \"method\": \"noise\"");
    t.window = fractals::Window{{w[0], w[1]}, {w[2], w[3]}};
  }
  if (f.has("frequency")) {
    t.frequency = finite(f["frequency"], f.at("frequency"));
    if (!(t.frequency > 0.0))
      throw core::InputError(f.at("frequency") + " = " + core::format_number(t.frequency) +
                             ": must be positive");
  }
  if (f.has("octaves")) t.octaves = whole(f["octaves"], f.at("octaves"), 0, 48);
  if (f.has("quads")) t.quads = boolean(f["quads"], f.at("quads"));
  return t;
}

Heightfield parse_heightfield(const json& v, const std::string& path,
                              const std::filesystem::path& folder) {
  Heightfield h;
  auto image = [&](const json& name, const std::string& at) {
    h.path = file_path(name, at, folder);
    if (!meshing::is_raster_path(h.path))
      throw core::InputError(at + ": " + h.path.string() +
                             " is not an elevation image; expected .png, .exr, .tif or .tiff");
  };
  if (v.is_string()) {
    image(v, path);
    return h;
  }
  const Fields f(v, path, {"file", "scale", "quads"});
  if (!f.has("file")) throw core::InputError(path + ": file is missing");
  image(f["file"], f.at("file"));
  if (f.has("scale")) {
    h.placement.scale = vec3(f["scale"], f.at("scale"));
    if (!(h.placement.scale.x > 0.0 && h.placement.scale.y > 0.0 && h.placement.scale.z > 0.0))
      throw core::InputError(f.at("scale") + ": each of Sx, Sy, Sz must be positive");
  }
  if (f.has("quads")) h.placement.quads = boolean(f["quads"], f.at("quads"));
  return h;
}

fractals::TreeOptions parse_tree(const json& v, const std::string& path) {
  const Fields f(v, path,
                 {"depth", "branches", "angle", "length-ratio", "radius-ratio", "twist", "sides"});
  fractals::TreeOptions t;
  if (f.has("depth")) t.depth = integer(f["depth"], f.at("depth"));
  if (f.has("branches")) t.branches = integer(f["branches"], f.at("branches"));
  if (f.has("angle")) t.angle = finite(f["angle"], f.at("angle"));
  if (f.has("length-ratio")) t.length_ratio = finite(f["length-ratio"], f.at("length-ratio"));
  if (f.has("radius-ratio")) t.radius_ratio = finite(f["radius-ratio"], f.at("radius-ratio"));
  if (f.has("twist")) t.twist = finite(f["twist"], f.at("twist"));
  if (f.has("sides")) t.sides = integer(f["sides"], f.at("sides"));
  return t;
}

int parse_depth(const json& v, const std::string& path, int fallback) {
  const Fields f(v, path, {"depth"});
  return f.has("depth") ? integer(f["depth"], f.at("depth")) : fallback;
}

struct Reader {
  std::string_view source;
  std::filesystem::path folder;
  int depth = 0;  // of group nesting

  Node node(const json& v, const std::string& path) {
    std::vector<std::string_view> known{"name", "transform", "material", "layer", "contours"};
    known.insert(known.end(), std::begin(kContentKeys), std::end(kContentKeys));
    const Fields f(v, path, known);
    Node n;
    if (f.has("name")) n.name = text(f["name"], f.at("name"));
    if (f.has("transform")) n.transform = parse_transform(f["transform"], f.at("transform"));
    if (f.has("material")) n.material = parse_material(f["material"], f.at("material"));
    if (f.has("contours")) n.contours = parse_contours(f["contours"], f.at("contours"));
    if (f.has("layer")) {
      n.layer = text(f["layer"], f.at("layer"));
      if (n.layer->empty()) throw core::InputError(f.at("layer") + ": the layer name is empty");
    }
    std::vector<std::string_view> contents;
    for (std::string_view k : kContentKeys)
      if (f.has(k)) contents.push_back(k);
    if (contents.empty())
      throw core::InputError(
          path + ": the object has no content; expected one of " +
          join(std::vector<std::string_view>(std::begin(kContentKeys), std::end(kContentKeys))));
    if (contents.size() > 1)
      throw core::InputError(path + ": the object has both " + std::string(contents[0]) + " and " +
                             std::string(contents[1]) + "; an object holds one content");
    const std::string_view key = contents[0];
    const json& c = f[key];
    const std::string at = f.at(key);
    if (key == "mesh") {
      MeshFile m{file_path(c, at, folder)};
      if (!meshing::is_mesh_path(m.path))
        throw core::InputError(
            at + ": " + m.path.string() +
            " is not a mesh file (.obj .off .ply .stl); surfaces and .bpt patches "
            "are \"surface\" objects, elevation images \"heightfield\" objects");
      n.content = m;
    } else if (key == "gltf") {
      GltfFile g{file_path(c, at, folder)};
      if (!is_gltf_path(g.path))
        throw core::InputError(at + ": " + g.path.string() + " is not a glTF model (.gltf .glb)");
      n.content = g;
    } else if (key == "teapot") {
      n.content = parse_teapot(c, at);
    } else if (key == "surface") {
      n.content = parse_surfaces(c, at, folder, source);
    } else if (key == "curves") {
      n.content = parse_curves(c, at, folder, source);
    } else if (key == "polylines") {
      n.content = parse_polylines(c, at);
    } else if (key == "terrain") {
      n.content = Terrain{parse_terrain(c, at)};
    } else if (key == "heightfield") {
      n.content = parse_heightfield(c, at, folder);
    } else if (key == "tree") {
      n.content = Tree{parse_tree(c, at)};
    } else if (key == "sierpinski-tetrahedron") {
      n.content = SierpinskiTetrahedron{parse_depth(c, at, 4)};
    } else if (key == "sierpinski") {
      n.content = SierpinskiGasket{parse_depth(c, at, 6)};
    } else if (key == "snowflake") {
      n.content = Snowflake{parse_depth(c, at, 5)};
    } else {
      n.content = Group{nodes(c, at)};
    }
    return n;
  }

  std::vector<Node> nodes(const json& v, const std::string& path) {
    constexpr int kMaxNesting = 64;
    if (++depth > kMaxNesting)
      throw core::InputError(path + ": groups are nested more than " + std::to_string(kMaxNesting) +
                             " deep");
    std::vector<Node> out;
    const json& items = list(v, path);
    for (std::size_t i = 0; i < items.size(); ++i) out.push_back(node(items[i], indexed(path, i)));
    --depth;
    return out;
  }
};

}  // namespace

Scene parse_scene_file(std::string_view text, std::string_view source,
                       const std::filesystem::path& folder) {
  // Deeply nested JSON is refused before nlohmann's recursive parser sees it.
  int nesting = 0, deepest = 0;
  bool in_string = false, escaped = false;
  for (char ch : text) {
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (ch == '\\')
        escaped = true;
      else if (ch == '"')
        in_string = false;
    } else if (ch == '"') {
      in_string = true;
    } else if (ch == '[' || ch == '{') {
      deepest = std::max(deepest, ++nesting);
    } else if (ch == ']' || ch == '}') {
      --nesting;
    }
  }
  if (deepest > 512)
    throw core::InputError(std::string(source) + ": JSON nested " + std::to_string(deepest) +
                           " levels deep; a scene file may nest at most 512");
  const json document = parse_json(text, source);
  try {
    const Fields f(document, "", {"camera", "lights", "drawing", "render", "objects"});
    if (!f.has("objects"))
      throw core::InputError("objects is missing; a scene file lists its objects");
    Scene scene;
    if (f.has("camera")) scene.camera = parse_camera(f["camera"]);
    if (f.has("lights")) scene.lights = parse_lights(f["lights"]);
    if (f.has("drawing")) scene.drawing = parse_drawing(f["drawing"]);
    if (f.has("render")) scene.render = parse_render(f["render"]);
    Reader reader{source, folder};
    scene.objects = reader.nodes(f["objects"], "objects");
    return scene;
  } catch (const core::InputError& e) {
    const std::string message = e.what();
    // Errors of inline curves and surfaces already name the source.
    if (message.rfind(std::string(source) + ": ", 0) == 0) throw;
    throw e.in(source);
  }
}

Scene read_scene_file(const std::filesystem::path& path) {
  const std::string text = core::read_input_file(path, "scene");
  return parse_scene_file(text, path.string(), path.parent_path());
}

bool looks_like_scene_file(std::string_view text) {
  try {
    const json document = json::parse(text.begin(), text.end());
    return document.is_object() && document.contains("objects");
  } catch (const json::exception&) {
    return false;
  }
}

}  // namespace sightline::scene
