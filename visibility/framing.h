#pragma once

#include <optional>

#include <glm/glm.hpp>

#include "core/box.h"
#include "visibility/camera.h"

namespace sightline::visibility {

// What a user asks of a camera (DESIGN.md's camera options): every part may
// be left out, to be framed on the scene.
struct CameraRequest {
  std::optional<glm::dvec3> eye, target, up;
  std::optional<double> fov;    // perspective vertical field of view, degrees
  std::optional<double> ortho;  // orthographic view height (instead of fov)
  std::optional<glm::ivec2> size;
};

// `base` with every part that `over` gives replaced (a command line over a
// scene file). A projection given in `over` (fov or ortho) replaces both of
// the base's.
CameraRequest overridden(const CameraRequest& base, const CameraRequest& over);

// The camera the request asks for, framed on `box` where it says nothing:
// the target is the box's centre; the eye looks at the target from the
// direction (4, -6, 3), in perspective from the nearest distance at which
// every corner of the box lies inside the view with an 8% border
// (orthographic: four radii of the box's sphere away);
// up is +z, the field of view 35 degrees, the size 800 x 600. An empty box
// frames the origin. The camera is not checked; make_view does that.
Camera frame_camera(const CameraRequest& request, const core::Box3& box);

}  // namespace sightline::visibility
