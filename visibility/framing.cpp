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
  const glm::dvec3 toward_eye = glm::normalize(glm::dvec3(4.0, -6.0, 3.0));
  const double radius = std::max(0.5 * glm::length(hi - lo), 1e-9);
  const double margin = 1.08;
  if (ortho) {
    camera.eye = camera.target + 4.0 * radius * toward_eye;
    return camera;
  }
  // The nearest eye from which every corner of the box lies inside the view,
  // `margin` in from its edges: for a corner at `depth` toward the eye and
  // (x, y) across the view, the eye's distance D must give
  // (D - depth) tan(half-angle) >= margin |x| (and |y|).
  const double aspect = double(camera.width) / camera.height;
  const double tan_v = std::tan(glm::radians(camera.fov) / 2), tan_h = tan_v * aspect;
  const glm::dvec3 right = glm::cross(-toward_eye, camera.up);
  if (!(glm::length(right) > 1e-9) || !(tan_v > 0.0)) {
    // No view basis (up along the view, or a bad field of view, which
    // make_view refuses): the bounding sphere in the smaller half-angle.
    const double half = std::atan(tan_v * std::min(1.0, aspect));
    camera.eye = camera.target + margin * radius / std::sin(half) * toward_eye;
    return camera;
  }
  const glm::dvec3 r = glm::normalize(right), u = glm::cross(r, -toward_eye);
  double distance = 1e-9 * radius;
  for (int k = 0; k < 8; ++k) {
    const glm::dvec3 corner(k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z);
    const glm::dvec3 o = corner - camera.target;
    const double depth = glm::dot(o, toward_eye);
    distance = std::max({distance, depth + margin * std::abs(glm::dot(o, r)) / tan_h,
                         depth + margin * std::abs(glm::dot(o, u)) / tan_v, depth + 1e-3 * radius});
  }
  camera.eye = camera.target + distance * toward_eye;
  return camera;
}

}  // namespace sightline::visibility
