#include "apps/camera_options.h"

#include <cmath>

#include <CLI/CLI.hpp>

#include "apps/option_values.h"
#include "curves/input_error.h"

namespace sightline::apps {

void add_camera_options(CLI::App& command, CameraOptions& options) {
  command.add_option("--eye", options.eye, "Eye position x,y,z (default: framed on the scene)");
  command.add_option("--target", options.target,
                     "Point looked at, x,y,z (default: the centre of the scene)");
  command.add_option("--up", options.up, "Up direction x,y,z")->capture_default_str();
  auto* fov =
      command.add_option("--fov", options.fov, "Perspective vertical field of view, degrees")
          ->capture_default_str();
  auto* ortho = command.add_option("--ortho", options.ortho,
                                   "Orthographic view height in world units (instead of --fov)");
  fov->excludes(ortho);
  command.add_option("--size", options.size, "Image size WxH in pixels")->capture_default_str();
}

visibility::View make_view(const CameraOptions& options, const meshing::Polyhedron& mesh) {
  glm::dvec3 lo(1e300), hi(-1e300);
  for (auto v : mesh.vertices()) {
    lo = glm::min(lo, meshing::to_glm(mesh.point(v)));
    hi = glm::max(hi, meshing::to_glm(mesh.point(v)));
  }
  if (mesh.n_vertices() == 0) lo = hi = glm::dvec3(0.0);
  return make_view(options, lo, hi);
}

visibility::View make_view(const CameraOptions& options, const glm::dvec3& lo,
                           const glm::dvec3& hi) {
  visibility::Camera camera;
  const auto [w, h] = parse_size(options.size, "--size", 1, visibility::kMaxImageSide, "800x600");
  camera.width = w;
  camera.height = h;
  camera.up = parse_vec3(options.up, "--up");
  const double radius = std::max(0.5 * glm::length(hi - lo), 1e-9);
  camera.target = options.target.empty() ? 0.5 * (lo + hi) : parse_vec3(options.target, "--target");
  const bool ortho = options.ortho != 0.0 || std::isnan(options.ortho);
  camera.projection =
      ortho ? visibility::Projection::orthographic : visibility::Projection::perspective;
  camera.fov = options.fov;
  if (!(options.fov > 0.0 && options.fov < 180.0))
    throw curves::InputError("--fov " + curves::format_number(options.fov) +
                             ": the field of view must lie strictly between 0 and 180 degrees");
  // Fit the bounding sphere: its angular radius must fit the smaller half-angle.
  const double aspect = double(w) / h;
  const double half = std::atan(std::tan(glm::radians(options.fov) / 2) * std::min(1.0, aspect));
  const double margin = 1.08;
  if (ortho) {
    if (!(options.ortho > 0.0) || !std::isfinite(options.ortho))
      throw curves::InputError("--ortho " + curves::format_number(options.ortho) +
                               ": the view height must be a positive number");
    camera.ortho_height = options.ortho;
  }
  if (options.eye.empty()) {
    const double distance = ortho ? 4.0 * radius : margin * radius / std::sin(half);
    camera.eye = camera.target + distance * glm::normalize(glm::dvec3(4.0, -6.0, 3.0));
  } else {
    camera.eye = parse_vec3(options.eye, "--eye");
  }
  try {
    return visibility::make_view(camera);
  } catch (const curves::InputError& e) {
    throw e.in("camera options");
  }
}

}  // namespace sightline::apps
