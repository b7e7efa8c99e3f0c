#include "fractals/plane_view.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/input_error.h"

namespace sightline::fractals {

void check_plane_view(const PlaneView& view) {
  using core::format_number;
  if (!std::isfinite(view.center.x) || !std::isfinite(view.center.y)) {
    throw core::InputError("window centre " + core::format_number(view.center.x) + "," +
                           core::format_number(view.center.y) + " must be finite");
  }
  if (!(std::isfinite(view.scale) && view.scale > 0.0)) {
    throw core::InputError("window scale " + core::format_number(view.scale) +
                           " must be a finite positive height");
  }
  if (view.width < 1 || view.height < 1 || view.width > 32768 || view.height > 32768) {
    throw core::InputError("image size " + std::to_string(view.width) + "x" +
                           std::to_string(view.height) + " must be within 1..32768 per side");
  }
  // Neighbouring pixels must map to different doubles: a pixel must span more
  // than a few units in the last place of the window's coordinates.
  const double reach = std::max(
      {std::abs(view.center.x), std::abs(view.center.y), view.scale * view.width / view.height});
  if (!(reach < 1e300) || !(view.pixel_size() > 8.0 * 0x1.0p-52 * reach)) {
    throw core::InputError("window scale " + core::format_number(view.scale) + " at centre " +
                           core::format_number(view.center.x) + "," +
                           core::format_number(view.center.y) +
                           " is beyond double precision (neighbouring pixels would coincide)");
  }
}

}  // namespace sightline::fractals
