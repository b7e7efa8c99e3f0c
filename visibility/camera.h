#pragma once

#include <glm/glm.hpp>

namespace sightline::visibility {

enum class Projection { perspective, orthographic };

// The view of DESIGN.md: the camera at `eye` looks toward `target`, with `up`
// projected to the image's up direction; a perspective vertical field of view
// in degrees or an orthographic view height in world units; an image of
// `width` x `height` pixels. A point with normalized device coordinates (x, y)
// lands at image coordinates ((x+1)/2 W, (1-y)/2 H): origin top-left, y down.
struct Camera {
  glm::dvec3 eye{4.0, -6.0, 3.0};
  glm::dvec3 target{0.0, 0.0, 0.0};
  glm::dvec3 up{0.0, 0.0, 1.0};
  Projection projection = Projection::perspective;
  double fov = 35.0;          // vertical field of view, degrees, in (0, 180)
  double ortho_height = 2.0;  // orthographic view height, world units, > 0
  int width = 800;            // pixels, 1..kMaxImageSide
  int height = 600;
  // Distance of the near plane from the eye along the view axis; geometry
  // nearer than this is clipped away. 0 chooses 1e-3 |target - eye|.
  double near = 0.0;
};

// The largest image side accepted, in pixels.
inline constexpr int kMaxImageSide = 32768;

// A camera made ready to project: its matrices and the near plane.
struct View {
  Camera camera;
  glm::dmat4 world_to_view;  // glm::lookAt: the eye at the origin looking down -z
  glm::dmat4 view_to_clip;   // glm::perspective (far at infinity) or glm::ortho
  // The perspective-normalizing transform: view-space points (homogeneous) to
  // (px w, py w, depth w, w), so that after the division by w a perspective
  // view becomes a parallel projection along the depth axis. Planes stay
  // planes and lines stay lines for points in front of the eye, so visibility
  // is decided in one space for both projections. Depth grows with the
  // distance from the eye: -scale / w in perspective, w / scale in
  // orthographic, where w is the distance along the view axis.
  glm::dmat4 normalizing;
  glm::dmat4 image_to_view;  // the inverse of `normalizing`
  glm::dmat4 view_to_world;  // the inverse of `world_to_view`
  double near = 0.0;         // resolved near-plane distance, > 0
  double scale = 1.0;        // |target - eye|
  glm::dvec3 forward;        // unit view direction

  // The point in view coordinates (x right, y up, looking down -z).
  glm::dvec3 to_view(const glm::dvec3& world) const {
    return glm::dvec3(world_to_view * glm::dvec4(world, 1.0));
  }
  // Distance of a view-space point in front of the eye along the view axis.
  static double distance(const glm::dvec3& view_point) { return -view_point.z; }
  // A view-space point with distance >= near as (px, py, depth) in the
  // perspective-normalized space: image coordinates in pixels and depth.
  glm::dvec3 to_image(const glm::dvec3& view_point) const;
  // The inverse of to_image: the view-space point at image (px, py) and depth.
  glm::dvec3 from_image(const glm::dvec3& image_point) const {
    const glm::dvec4 h = image_to_view * glm::dvec4(image_point, 1.0);
    return glm::dvec3(h) / h.w;
  }
  glm::dvec3 to_world(const glm::dvec3& view_point) const {
    return glm::dvec3(view_to_world * glm::dvec4(view_point, 1.0));
  }
  // The depth (as to_image gives it) of points on the near plane.
  double near_depth() const;
  // Positive when a face through `point` with outward `normal` turns toward
  // the eye (front-facing), negative when it turns away, zero when edge-on.
  // Both arguments in world coordinates.
  double facing(const glm::dvec3& point, const glm::dvec3& normal) const;
};

// The view of a camera. Throws core::InputError naming the field when the
// camera has no meaning: a coordinate that is not finite, the target equal to
// the eye, an up vector that is zero or parallel to the view direction, a field
// of view outside (0, 180) degrees, a view height or near distance that is not
// positive, or an image size outside 1..kMaxImageSide.
View make_view(const Camera& camera);

}  // namespace sightline::visibility
