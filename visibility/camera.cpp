#include "visibility/camera.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "core/input_error.h"

namespace sightline::visibility {

namespace {

using core::format_number;
using core::InputError;

std::string format(const glm::dvec3& v) {
  return core::format_number(v.x) + "," + core::format_number(v.y) + "," + core::format_number(v.z);
}

void check_finite(const glm::dvec3& v, const char* field) {
  if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
    throw core::InputError(std::string("camera ") + field + " " + format(v) +
                           ": every coordinate must be a finite number");
}

}  // namespace

glm::dvec3 View::to_image(const glm::dvec3& view_point) const {
  const glm::dvec4 h = normalizing * glm::dvec4(view_point, 1.0);
  return glm::dvec3(h) / h.w;
}

double View::near_depth() const {
  return to_image({0.0, 0.0, -near}).z;
}

double View::facing(const glm::dvec3& point, const glm::dvec3& normal) const {
  if (camera.projection == Projection::orthographic) return -glm::dot(forward, normal);
  return glm::dot(camera.eye - point, normal);
}

View make_view(const Camera& camera) {
  check_finite(camera.eye, "eye");
  check_finite(camera.target, "target");
  check_finite(camera.up, "up");
  const glm::dvec3 direction = camera.target - camera.eye;
  const double size = std::max({glm::length(camera.eye), glm::length(camera.target), 1e-300});
  const double scale = glm::length(direction);
  if (!(scale > 1e-12 * size))
    throw core::InputError("camera target " + format(camera.target) + " equals the eye " +
                           format(camera.eye) + "; the camera needs a direction to look in");
  const double up_length = glm::length(camera.up);
  if (!(up_length > 0.0))
    throw core::InputError("camera up " + format(camera.up) + " is the zero vector");
  if (glm::length(glm::cross(direction / scale, camera.up / up_length)) < 1e-9)
    throw core::InputError(
        "camera up " + format(camera.up) +
        " is parallel to the view direction from the eye to the target; choose an "
        "up vector across the view");
  if (camera.width < 1 || camera.height < 1 || camera.width > kMaxImageSide ||
      camera.height > kMaxImageSide)
    throw core::InputError("camera size " + std::to_string(camera.width) + "x" +
                           std::to_string(camera.height) + ": each side must be between 1 and " +
                           std::to_string(kMaxImageSide) + " pixels");
  if (camera.projection == Projection::perspective && !(camera.fov > 0.0 && camera.fov < 180.0))
    throw core::InputError("camera fov " + core::format_number(camera.fov) +
                           ": the field of view must lie strictly between 0 and 180 degrees");
  if (camera.projection == Projection::orthographic &&
      !(camera.ortho_height > 0.0 && std::isfinite(camera.ortho_height)))
    throw core::InputError("camera ortho " + core::format_number(camera.ortho_height) +
                           ": the view height must be a positive number");
  if (!(camera.near >= 0.0 && std::isfinite(camera.near)))
    throw core::InputError("camera near " + core::format_number(camera.near) +
                           ": the near distance must be a positive number (0 chooses one)");

  View view;
  view.camera = camera;
  view.scale = scale;
  view.forward = direction / scale;
  view.near = camera.near > 0.0 ? camera.near : 1e-3 * scale;
  view.world_to_view = glm::lookAt(camera.eye, camera.target, camera.up);
  const double w = camera.width, h = camera.height, aspect = w / h;
  // Rows of the normalizing transform (GLM matrices are column-major: m[col][row]).
  glm::dmat4 n(0.0);
  if (camera.projection == Projection::perspective) {
    view.view_to_clip = glm::infinitePerspective(glm::radians(camera.fov), aspect, view.near);
    const glm::dmat4& p = view.view_to_clip;
    // x_clip, y_clip and w_clip = -z come from the projection; the depth row
    // is the constant -scale, so that depth = -scale / w after the division.
    for (int col = 0; col < 4; ++col) {
      n[col][0] = 0.5 * w * (p[col][0] + p[col][3]);
      n[col][1] = 0.5 * h * (p[col][3] - p[col][1]);
      n[col][3] = p[col][3];
    }
    n[3][2] = -scale;
  } else {
    const double half_h = 0.5 * camera.ortho_height, half_w = half_h * aspect;
    view.view_to_clip = glm::ortho(-half_w, half_w, -half_h, half_h, view.near, 1e300);
    const glm::dmat4& p = view.view_to_clip;
    for (int col = 0; col < 4; ++col) {
      n[col][0] = 0.5 * w * (p[col][0] + p[col][3]);
      n[col][1] = 0.5 * h * (p[col][3] - p[col][1]);
      n[col][3] = p[col][3];
    }
    n[2][2] = -1.0 / scale;  // depth = -z / scale
  }
  view.normalizing = n;
  view.image_to_view = glm::inverse(n);
  view.view_to_world = glm::inverse(view.world_to_view);
  return view;
}

}  // namespace sightline::visibility
