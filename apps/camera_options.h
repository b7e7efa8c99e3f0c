#pragma once

#include <string>

#include "meshing/polyhedron.h"
#include "visibility/camera.h"

namespace CLI {
class App;
}

namespace sightline::apps {

// The camera options of DESIGN.md, shared by every subcommand that takes a
// view: --eye x,y,z --target x,y,z --up x,y,z (--fov DEG | --ortho HEIGHT)
// --size WxH.
struct CameraOptions {
  std::string eye, target, up = "0,0,1";
  double fov = 35.0;
  double ortho = 0.0;
  std::string size = "800x600";
};

void add_camera_options(CLI::App& command, CameraOptions& options);

// The view the options describe, for a scene in the box [lo, hi] (or the
// mesh's bounding box). Where --target is not given it is the box's centre; where --eye is not
// given the eye looks at the target from the direction (4, -6, 3), far enough back for the bounding
// sphere to fill the view.
// Throws curves::InputError naming the option for a bad value, a target equal
// to the eye or an up vector parallel to the view.
visibility::View make_view(const CameraOptions& options, const glm::dvec3& lo,
                           const glm::dvec3& hi);
visibility::View make_view(const CameraOptions& options, const meshing::Polyhedron& mesh);

}  // namespace sightline::apps
