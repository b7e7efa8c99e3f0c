// View-frustum culling of bounding boxes (the object hierarchy of Clark 1976):
// a box is outside when its eight corners all lie in the outer half-space of
// one plane of the frustum. Each side plane is a linear function of the
// homogeneous clip coordinates (x - w, x + w, y - w, y + w), so the test holds
// for corners behind the eye as well.
#include "visibility/view_culling.h"

namespace sightline::visibility {

bool box_outside_view(const core::Box3& box, const View& view) {
  if (box.empty()) return true;
  bool near = true, right = true, left = true, top = true, bottom = true;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 p((corner & 1) ? box.hi.x : box.lo.x, (corner & 2) ? box.hi.y : box.lo.y,
                       (corner & 4) ? box.hi.z : box.lo.z);
    const glm::dvec3 v = view.to_view(p);
    const glm::dvec4 c = view.view_to_clip * glm::dvec4(v, 1.0);
    near = near && View::distance(v) < view.near;
    right = right && c.x > c.w;
    left = left && c.x < -c.w;
    top = top && c.y > c.w;
    bottom = bottom && c.y < -c.w;
  }
  return near || right || left || top || bottom;
}

}  // namespace sightline::visibility
