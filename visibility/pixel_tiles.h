#pragma once

#include <algorithm>

namespace sightline::visibility {

// An image cut into square tiles of kSize x kSize pixels, row by row of
// tiles, for the per-pixel loops that cast rays: neighbouring pixels' rays
// walk the same nodes of a hierarchy, which stay in cache over a tile, while
// a whole row of pixels walks more than a core's cache holds.
struct PixelTiles {
  static constexpr int kSize = 16;
  struct Tile {
    int x0, y0, x1, y1;  // pixels [x0, x1) x [y0, y1)
  };

  PixelTiles(int image_width, int image_height)
      : width(image_width),
        height(image_height),
        across((image_width + kSize - 1) / kSize),
        down((image_height + kSize - 1) / kSize) {}
  int count() const { return across * down; }
  Tile operator[](int i) const {
    const int x0 = (i % across) * kSize, y0 = (i / across) * kSize;
    return {x0, y0, std::min(x0 + kSize, width), std::min(y0 + kSize, height)};
  }

  int width, height, across, down;
};

}  // namespace sightline::visibility
