#include "apps/camera_options.h"

#include <cmath>

#include <CLI/CLI.hpp>

#include "apps/option_values.h"
#include "core/input_error.h"

namespace sightline::apps {

void add_camera_options(CLI::App& command, CameraOptions& options) {
  command.add_option("--eye", options.eye, "Eye position x,y,z (default: framed on the scene)");
  command.add_option("--target", options.target,
                     "Point looked at, x,y,z (default: the centre of the scene)");
  command.add_option("--up", options.up, "Up direction x,y,z (default 0,0,1)");
  auto* fov = command.add_option("--fov", options.fov,
                                 "Perspective vertical field of view, degrees (default 35)");
  auto* ortho = command.add_option("--ortho", options.ortho,
                                   "Orthographic view height in world units (instead of --fov)");
  fov->excludes(ortho);
  command.add_option("--size", options.size, "Image size WxH in pixels (default 800x600)");
}

visibility::CameraRequest camera_request(const CameraOptions& options) {
  visibility::CameraRequest request;
  if (!options.eye.empty()) request.eye = parse_vec3(options.eye, "--eye");
  if (!options.target.empty()) request.target = parse_vec3(options.target, "--target");
  if (!options.up.empty()) request.up = parse_vec3(options.up, "--up");
  if (!options.fov.empty()) {
    const double fov = parse_numbers(options.fov, "--fov", 1, "35")[0];
    if (!(fov > 0.0 && fov < 180.0))
      throw core::InputError("--fov " + options.fov +
                             ": the field of view must lie strictly between 0 and 180 degrees");
    request.fov = fov;
  }
  if (!options.ortho.empty()) {
    const auto ortho = parse_numbers(options.ortho, "--ortho", 1, "2")[0];
    if (!(ortho > 0.0))
      throw core::InputError("--ortho " + options.ortho +
                             ": the view height must be a positive number");
    request.ortho = ortho;
  }
  if (!options.size.empty()) {
    const auto [w, h] = parse_size(options.size, "--size", 1, visibility::kMaxImageSide, "800x600");
    request.size = glm::ivec2(w, h);
  }
  return request;
}

bool any_given(const CameraOptions& o) {
  return !(o.eye.empty() && o.target.empty() && o.up.empty() && o.fov.empty() && o.ortho.empty() &&
           o.size.empty());
}

visibility::View make_view(const visibility::CameraRequest& request, const core::Box3& box,
                           const std::string& context) {
  try {
    return visibility::make_view(visibility::frame_camera(request, box));
  } catch (const core::InputError& e) {
    throw e.in(context);
  }
}

ViewedScene place_and_view(const scene::Scene& scene, const std::string& source,
                           const CameraOptions& camera) {
  const visibility::CameraRequest request =
      visibility::overridden(scene.camera, camera_request(camera));
  ViewedScene out{scene::place(scene, source), {}};
  out.view =
      make_view(request, out.placed.box,
                source.empty() || any_given(camera) ? "camera options" : source + ": camera");
  // Tessellations to a tolerance in pixels, made again for the view that
  // their uniform grid framed.
  if (scene::needs_view(scene)) out.placed = scene::place(scene, source, &out.view);
  return out;
}

}  // namespace sightline::apps
