// Hillshading (Horn 1981, "Hill shading and the reflectance map"; the shaded
// relief of GRASS's r.shaded.relief and GDAL's gdaldem):
//   1. Each sample's 3 x 3 window a b c / d e f / g h i (rows from the top),
//      completed past the border by linear extrapolation;
//   2. Horn's differences x = ((a + 2d + g) - (c + 2f + i)) / cell and
//      y = ((g + 2h + i) - (a + 2b + c)) / cell (y toward north: down the
//      rows as GDAL takes a raster without georeferencing, or up), the
//      slope's tangent z/8 of their length and its aspect atan2(y, x);
//   3. Lambert's cosine for the sun: (sin alt - cos alt (z/8) |(x, y)|
//      sin(aspect - az)) / sqrt(1 + (z/8)^2 |(x, y)|^2), as a grey level
//      1 + 254 max(cos, 0) (GDAL's byte scale, 0 left for no data).
#include "visibility/hillshade.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "core/input_error.h"

namespace sightline::visibility {

namespace {

void check(const meshing::Raster& heights, const HillshadeOptions& o) {
  if (heights.width < 2 || heights.height < 2 || heights.channels != 1)
    throw core::InputError(
        "hillshade: the heights must be one channel of at least 2 x 2 samples, "
        "got " +
        std::to_string(heights.width) + " x " + std::to_string(heights.height) + " x " +
        std::to_string(heights.channels));
  for (std::size_t i = 0; i < heights.values.size(); ++i)
    if (!std::isfinite(heights.values[i]))
      throw core::InputError("hillshade: the height at column " +
                             std::to_string(i % heights.width) + ", row " +
                             std::to_string(i / heights.width) + " is not finite");
  if (!std::isfinite(o.azimuth) || !std::isfinite(o.altitude))
    throw core::InputError("hillshade: the azimuth and altitude must be finite");
  if (!(o.cell_size > 0.0) || !std::isfinite(o.cell_size))
    throw core::InputError("hillshade: cell size " + core::format_number(o.cell_size) +
                           ": must be positive");
  if (!(o.z_factor > 0.0) || !std::isfinite(o.z_factor))
    throw core::InputError("hillshade: z-factor " + core::format_number(o.z_factor) +
                           ": must be positive");
}

}  // namespace

meshing::Raster hillshade(const meshing::Raster& heights, const HillshadeOptions& options) {
  check(heights, options);
  const int w = heights.width, h = heights.height;
  auto at = [&](int x, int y) { return static_cast<double>(heights.at(x, y, 0)); };
  const double degrees = M_PI / 180.0;
  const double sin_alt = std::sin(options.altitude * degrees);
  const double zf = options.z_factor / 8.0;
  const double cos_alt_zf = std::cos(options.altitude * degrees) * zf;
  const double az = options.azimuth * degrees;
  meshing::Raster out(w, h, 1);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      // Step 1. In the first and last rows the columns past the sides repeat
      // the side column and the missing row is extrapolated down each column;
      // in the other rows the missing columns are extrapolated along the row
      // (as GDAL's 3 x 3 processing completes its windows).
      const bool end_row = y == 0 || y == h - 1;
      std::array<std::array<double, 3>, 3> win;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int sy = y + dy;
          int sx = x + dx;
          if (end_row) sx = std::clamp(sx, 0, w - 1);
          double v;
          if (sy < 0 || sy >= h) {
            const int edge = sy < 0 ? 0 : h - 1, inner = sy < 0 ? 1 : h - 2;
            v = 2.0 * at(sx, edge) - at(sx, inner);
          } else if (sx < 0 || sx >= w) {
            const int edge = sx < 0 ? 0 : w - 1, inner = sx < 0 ? 1 : w - 2;
            v = 2.0 * at(edge, sy) - at(inner, sy);
          } else {
            v = at(sx, sy);
          }
          win[dy + 1][dx + 1] = v;
        }
      }
      // Step 2.
      const double gx =
          ((win[0][0] + 2.0 * win[1][0] + win[2][0]) - (win[0][2] + 2.0 * win[1][2] + win[2][2])) /
          options.cell_size;
      const double gy =
          ((win[2][0] + 2.0 * win[2][1] + win[2][2]) - (win[0][0] + 2.0 * win[0][1] + win[0][2])) /
          (options.north == North::bottom ? options.cell_size : -options.cell_size);
      const double length2 = gx * gx + gy * gy;
      const double aspect = std::atan2(gy, gx);
      // Step 3.
      const double cosine = (sin_alt - cos_alt_zf * std::sqrt(length2) * std::sin(aspect - az)) /
                            std::sqrt(1.0 + zf * zf * length2);
      const double level = cosine <= 0.0 ? 1.0 : 1.0 + 254.0 * cosine;
      out.at(x, y, 0) = static_cast<float>(std::round(level) / 255.0);
    }
  }
  return out;
}

}  // namespace sightline::visibility
