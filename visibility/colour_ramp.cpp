#include "visibility/colour_ramp.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sightline::visibility {

glm::dvec3 ColourRamp::at(double value) const {
  if (!(value > stops.front().first)) return stops.front().second;
  if (!(value < stops.back().first)) return stops.back().second;
  const auto above = std::upper_bound(stops.begin(), stops.end(), value,
                                      [](double v, const auto& stop) { return v < stop.first; });
  const auto& [v0, c0] = *std::prev(above);
  const auto& [v1, c1] = *above;
  return glm::mix(c0, c1, (value - v0) / (v1 - v0));
}

ColourRamp terrain_ramp() {
  ColourRamp ramp;
  ramp.relative = true;
  ramp.stops = {
      {0.00, {0.010, 0.040, 0.150}},  // deep water
      {0.30, {0.040, 0.140, 0.320}},  // shallow water
      {0.31, {0.560, 0.480, 0.280}},  // sand
      {0.35, {0.110, 0.240, 0.050}},  // grass
      {0.55, {0.060, 0.160, 0.030}},  // forest
      {0.68, {0.220, 0.180, 0.130}},  // rock
      {0.82, {0.350, 0.330, 0.310}},  // high rock
      {0.90, {0.850, 0.870, 0.900}},  // snow
      {1.00, {0.950, 0.960, 0.980}},
  };
  return ramp;
}

double ramp_value(RampOf of, double z, const glm::dvec3& n) {
  if (of == RampOf::height) return z;
  return std::acos(std::clamp(std::abs(n.z), 0.0, 1.0)) * 180.0 / std::numbers::pi;
}

}  // namespace sightline::visibility
