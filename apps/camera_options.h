#pragma once

#include <string>

#include "core/box.h"
#include "scene/compose.h"
#include "scene/scene.h"
#include "visibility/camera.h"
#include "visibility/framing.h"

namespace CLI {
class App;
}

namespace sightline::apps {

// The camera options of DESIGN.md, shared by every subcommand that takes a
// view: --eye x,y,z --target x,y,z --up x,y,z (--fov DEG | --ortho HEIGHT)
// --size WxH, as given (empty: not given, left to the scene file or framing).
struct CameraOptions {
  std::string eye, target, up, fov, ortho, size;
};

void add_camera_options(CLI::App& command, CameraOptions& options);

// The options as a camera request. Throws core::InputError naming the
// option for a bad value.
visibility::CameraRequest camera_request(const CameraOptions& options);

// Whether any camera option was given.
bool any_given(const CameraOptions& options);

// The view of the request framed on `box` (visibility::frame_camera). Throws
// core::InputError "CONTEXT: ..." for a target equal to the eye or an up
// vector parallel to the view.
visibility::View make_view(const visibility::CameraRequest& request, const core::Box3& box,
                           const std::string& context = "camera options");

// A command's scene placed in the world and the view of it: the scene
// file's camera with the command line's options over it, framed on the
// placed scene's box. Camera errors name the scene file (`source`) unless the
// command line gave camera options or there is no scene file.
struct ViewedScene {
  scene::PlacedScene placed;
  visibility::View view;
};
ViewedScene place_and_view(const scene::Scene& scene, const std::string& source,
                           const CameraOptions& camera);

}  // namespace sightline::apps
