#pragma once

#include <glm/glm.hpp>

#include "fractals/fbm_noise.h"
#include "meshing/raster.h"

namespace sightline::fractals {

// Clouds: a 2D fBm field (fbm_noise) turned into cover by a threshold with a
// soft edge. `threshold` and `softness` are in units of the field's standard
// deviation sigma: cover is 0 below threshold - softness, 1 above threshold +
// softness, smoothstep between (threshold 0: half the sky is cloud).
struct CloudOptions {
  NoiseOptions noise{{0.5, 1.0, 1}, 2.0, 0};
  double threshold = 0.3;
  double softness = 0.6;
  glm::dvec3 sky{0.18, 0.40, 0.78};  // linear RGB
  glm::dvec3 cloud{1.0, 1.0, 1.0};
};

// The cloud cover of `window` as a width x height RGB image: sky and cloud
// colours mixed by the cover. Throws core::InputError for a bad window, size
// or options (softness must be positive and finite, threshold finite, colours
// within [0, 1]).
meshing::Raster clouds(const CloudOptions& options, const Window& window, int width, int height);

}  // namespace sightline::fractals
