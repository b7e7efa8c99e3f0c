#pragma once

#include <utility>
#include <vector>

#include <glm/glm.hpp>

namespace sightline::visibility {

// What a colour ramp is indexed by: a point's height (its world z) or its
// slope (the angle of its normal from the z axis, in degrees: 0 level, 90
// vertical).
enum class RampOf { height, slope };

// A colour ramp: stops (value, colour) at increasing values, the colour
// interpolated linearly between neighbouring stops and held beyond the ends.
// With `relative`, height values are fractions of the height range of the
// faces the ramp colours (0 the lowest point, 1 the highest). Colours are
// linear light.
struct ColourRamp {
  std::vector<std::pair<double, glm::dvec3>> stops;
  RampOf of = RampOf::height;
  bool relative = false;

  // The colour at `value` (nothing is checked; at least one stop).
  glm::dvec3 at(double value) const;
};

// The built-in `terrain` ramp over the height range: deep and shallow water,
// sand, grass, rock and snow.
ColourRamp terrain_ramp();

// The value a ramp of kind `of` reads at a point with height z and unit
// normal n: z, or the slope in degrees.
double ramp_value(RampOf of, double z, const glm::dvec3& n);

}  // namespace sightline::visibility
