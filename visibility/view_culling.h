#pragma once

#include "core/box.h"
#include "visibility/camera.h"

namespace sightline::visibility {

// Whether nothing of the box can be seen in the view: all of it lies nearer
// than the near plane, or all of it beyond one side of the view's frustum
// (left, right, top, bottom). Conservative: a box that is not outside may
// still show nothing. An empty box is outside.
bool box_outside_view(const core::Box3& box, const View& view);

}  // namespace sightline::visibility
