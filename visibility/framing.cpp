#include "visibility/framing.h"

#include <algorithm>
#include <cmath>

namespace sightline::visibility {

CameraRequest overridden(const CameraRequest& base, const CameraRequest& over) {
  CameraRequest out = base;
  if (over.eye) out.eye = over.eye;
  if (over.target) out.target = over.target;
  if (over.up) out.up = over.up;
  if (over.fov || over.ortho) {
    out.fov = over.fov;
    out.ortho = over.ortho;
  }
  if (over.size) out.size = over.size;
  return out;
}

Camera frame_camera(const CameraRequest& request, const core::Box3& box) {
  Camera camera;
  const glm::dvec3 lo = box.empty() ? glm::dvec3(0.0) : box.lo;
  const glm::dvec3 hi = box.empty() ? glm::dvec3(0.0) : box.hi;
  if (request.size) {
    camera.width = request.size->x;
    camera.height = request.size->y;
  }
  camera.up = request.up.value_or(glm::dvec3(0.0, 0.0, 1.0));
  camera.target = request.target.value_or(0.5 * (lo + hi));
  camera.fov = request.fov.value_or(35.0);
  const bool ortho = request.ortho.has_value();
  if (ortho) {
    camera.projection = Projection::orthographic;
    camera.ortho_height = *request.ortho;
  }
  if (request.eye) {
    camera.eye = *request.eye;
    return camera;
  }
  // Fit the bounding sphere: its angular radius must fit the smaller half-angle.
  const double radius = std::max(0.5 * glm::length(hi - lo), 1e-9);
  const double aspect = double(camera.width) / camera.height;
  const double half = std::atan(std::tan(glm::radians(camera.fov) / 2) * std::min(1.0, aspect));
  const double margin = 1.08;
  const double distance = ortho ? 4.0 * radius : margin * radius / std::sin(half);
  camera.eye = camera.target + distance * glm::normalize(glm::dvec3(4.0, -6.0, 3.0));
  return camera;
}

}  // namespace sightline::visibility
