#pragma once

#include "meshing/raster.h"

namespace sightline::visibility {

// Which way north lies in the raster. GDAL takes a raster without
// georeferencing as pixels one unit apart with y growing down the rows, so
// its north (+y) is the image's bottom and a sun at azimuth 315 lights the
// image from its lower left; `top` is the map convention (north up).
enum class North { bottom, top };

// The shaded relief of GIS tools: a sun at `azimuth` degrees clockwise from
// north and `altitude` degrees above the horizon lights the surface whose
// slope and aspect come from Horn's (1981) weighted differences over each
// sample's 3 x 3 window, samples `cell_size` apart, heights times `z_factor`.
struct HillshadeOptions {
  double azimuth = 315.0;
  double altitude = 45.0;
  double z_factor = 1.0;
  double cell_size = 1.0;
  North north = North::bottom;  // as gdaldem, for a raster without georeferencing
};

// The relief as grey levels, as GDAL's `gdaldem hillshade -compute_edges`
// writes them: 1 + 254 cos(angle between the surface normal and the sun),
// and 1 where the sun is behind the surface, so that 0 stays free for
// "no data"; the raster's values are level / 255 (one channel, the size of
// the heights), for an 8-bit file. Windows that reach past the border are
// completed as GDAL completes them: a missing row or column by linear
// extrapolation (2 a - b) from the two nearest (in the first and last rows,
// the columns past the sides repeat the side column). Throws core::InputError for
// heights smaller than 2 x 2, with more than one channel or a value that is
// not finite, and for options that are not finite (or a cell size or
// z-factor that is not positive).
meshing::Raster hillshade(const meshing::Raster& heights, const HillshadeOptions& options = {});

}  // namespace sightline::visibility
