#include "visibility/hillshade.h"

#include <cmath>

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include "core/input_error.h"

namespace sightline::visibility {
namespace {

// Given a plane z = 0.3 x + 0.7 r (x along the columns, r down the rows) and
// a sun at azimuth 300, altitude 35,
// Then every sample but the four corners (whose windows GDAL completes by
// repeating a column, not by extrapolation: gdaldem is the reference for
// those) is 1 + 254 cos of the angle between the plane's
// normal and the sun, rounded: with north down the rows (GDAL's frame for a
// raster without georeferencing) the normal is (-0.3, -0.7, 1) in (east,
// north, up); with north up, (-0.3, 0.7, 1).
TEST(Hillshade, APlaneIsLitByLambertsCosineEverywhere) {
  const double a = 0.3, c = 0.7;
  meshing::Raster heights(9, 7, 1);
  for (int r = 0; r < 7; ++r)
    for (int x = 0; x < 9; ++x) heights.at(x, r) = float(a * x + c * r);
  for (North north : {North::bottom, North::top}) {
    HillshadeOptions o;
    o.azimuth = 300.0;
    o.altitude = 35.0;
    o.north = north;
    const meshing::Raster relief = hillshade(heights, o);
    const glm::dvec3 normal = glm::normalize(glm::dvec3(-a, north == North::bottom ? -c : c, 1.0));
    const double az = glm::radians(o.azimuth), alt = glm::radians(o.altitude);
    const glm::dvec3 sun(std::sin(az) * std::cos(alt), std::cos(az) * std::cos(alt), std::sin(alt));
    const long expected = std::lround(1.0 + 254.0 * std::max(glm::dot(normal, sun), 0.0));
    for (int r = 0; r < 7; ++r)
      for (int x = 0; x < 9; ++x) {
        const bool corner = (x == 0 || x == 8) && (r == 0 || r == 6);
        if (corner) continue;
        EXPECT_EQ(std::lround(255.0 * relief.at(x, r)), expected) << x << "," << r;
      }
  }
  // Flat ground: sin(altitude); a slope facing away from a low sun: 1.
  HillshadeOptions o;
  for (auto& v : heights.values) v = 0.0f;
  EXPECT_EQ(std::lround(255.0 * hillshade(heights, o).at(4, 3)),
            std::lround(1.0 + 254.0 * std::sin(glm::radians(o.altitude))));
  for (int r = 0; r < 7; ++r)
    for (int x = 0; x < 9; ++x)
      heights.at(x, r) = float(5.0 * x);  // rising to the east: facing west
  o.azimuth = 90.0;                       // the sun in the east, behind the slope
  o.altitude = 5.0;
  EXPECT_EQ(std::lround(255.0 * hillshade(heights, o).at(4, 3)), 1);
}

TEST(Hillshade, RefusesBadHeightsAndOptions) {
  meshing::Raster one(1, 5, 1);
  EXPECT_THROW(hillshade(one), core::InputError);
  meshing::Raster heights(4, 4, 1);
  heights.at(2, 1) = NAN;
  EXPECT_THROW(hillshade(heights), core::InputError);
  heights.at(2, 1) = 0.0f;
  HillshadeOptions o;
  o.cell_size = 0.0;
  EXPECT_THROW(hillshade(heights, o), core::InputError);
  o = {};
  o.z_factor = INFINITY;
  EXPECT_THROW(hillshade(heights, o), core::InputError);
}

}  // namespace
}  // namespace sightline::visibility
