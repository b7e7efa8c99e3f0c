#include "meshing/raster_crop.h"

#include <string>

#include "core/input_error.h"

namespace sightline::meshing {

std::string window_problem(const RasterWindow& window, int width, int height) {
  if (window.width >= 1 && window.height >= 1 && window.x >= 0 && window.y >= 0 &&
      window.x <= width - window.width && window.y <= height - window.height)
    return {};
  return "the window must be non-empty and lie inside the " + std::to_string(width) + "x" +
         std::to_string(height) + " image";
}

Raster crop(const Raster& raster, const RasterWindow& window, int zoom) {
  const std::string name = std::to_string(window.x) + "," + std::to_string(window.y) + "," +
                           std::to_string(window.width) + "," + std::to_string(window.height);
  if (const std::string problem = window_problem(window, raster.width, raster.height);
      !problem.empty())
    throw core::InputError("crop " + name + ": " + problem);
  if (zoom < 1 || zoom > kMaxZoom)
    throw core::InputError("zoom " + std::to_string(zoom) + ": expected 1 to " +
                           std::to_string(kMaxZoom));
  if (double(window.width) * zoom * double(window.height) * zoom > double(kMaxRasterPixels))
    throw core::InputError("crop " + name + " zoomed " + std::to_string(zoom) +
                           " times passes the " + std::to_string(kMaxRasterPixels) +
                           " pixels an image may hold");
  Raster out(window.width * zoom, window.height * zoom, raster.channels);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      for (int c = 0; c < raster.channels; ++c)
        out.at(x, y, c) = raster.at(window.x + x / zoom, window.y + y / zoom, c);
  return out;
}

}  // namespace sightline::meshing
