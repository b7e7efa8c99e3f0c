#pragma once

#include <glm/glm.hpp>

namespace sightline::fractals {

// A window on the plane (or the complex plane, x real and y imaginary) drawn
// as a W x H image: `center` lands at the image centre, `scale` is the height
// of the window in plane units, and its width is scale * W / H. Image
// coordinates follow DESIGN.md (origin top-left, y down), so the plane's y
// axis points up the image.
struct PlaneView {
  glm::dvec2 center{0.0, 0.0};
  double scale = 3.0;
  int width = 800;
  int height = 600;

  double pixel_size() const { return scale / height; }
  // The plane point at image coordinates (px, py); pixel (i, j) has its centre
  // at (i + 0.5, j + 0.5).
  glm::dvec2 to_plane(double px, double py) const {
    const double s = pixel_size();
    return {center.x + (px - 0.5 * width) * s, center.y - (py - 0.5 * height) * s};
  }
  glm::dvec2 to_image(glm::dvec2 p) const {
    const double s = pixel_size();
    return {(p.x - center.x) / s + 0.5 * width, 0.5 * height - (p.y - center.y) / s};
  }
};

// Throws core::InputError unless the centre and scale are finite, the scale
// positive and the size within 1..32768 per side.
void check_plane_view(const PlaneView& view);

}  // namespace sightline::fractals
