// Clouds from fBm (Gardner, "Visual simulation of clouds", SIGGRAPH 1985, in
// the simplified form of a thresholded fractal field):
//   1. the fBm field over the window; 2. cover = smoothstep around the
//   threshold; 3. sky and cloud mixed by the cover.
#include "fractals/clouds.h"

#include <algorithm>
#include <cmath>

#include "core/input_error.h"

namespace sightline::fractals {

meshing::Raster clouds(const CloudOptions& options, const Window& window, int width, int height) {
  using core::format_number;
  if (!std::isfinite(options.threshold)) {
    throw core::InputError("cloud threshold " + core::format_number(options.threshold) +
                           " must be finite");
  }
  if (!(std::isfinite(options.softness) && options.softness > 0.0)) {
    throw core::InputError("cloud softness " + core::format_number(options.softness) +
                           " must be finite and positive");
  }
  for (const auto& colour : {options.sky, options.cloud}) {
    for (int c = 0; c < 3; ++c) {
      if (!(colour[c] >= 0.0 && colour[c] <= 1.0)) {
        throw core::InputError("cloud colour component " + core::format_number(colour[c]) +
                               " must lie in [0, 1]");
      }
    }
  }
  // 1. The field, in units of sigma.
  const meshing::Raster field = fbm_noise_heightfield(options.noise, window, width, height);
  const double sigma = options.noise.fbm.sigma;
  meshing::Raster image(width, height, 3);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      // 2. Cover.
      const double t = std::clamp((field.at(x, y) / sigma - options.threshold + options.softness) /
                                      (2.0 * options.softness),
                                  0.0, 1.0);
      const double cover = t * t * (3.0 - 2.0 * t);
      // 3. Colour.
      for (int c = 0; c < 3; ++c)
        image.at(x, y, c) = float(options.sky[c] + cover * (options.cloud[c] - options.sky[c]));
    }
  }
  return image;
}

}  // namespace sightline::fractals
