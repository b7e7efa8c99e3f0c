#include "fractals/point_density.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sightline::fractals {

meshing::Raster point_density(std::span<const glm::dvec2> points, const PlaneView& view) {
  check_plane_view(view);
  std::vector<unsigned> counts(std::size_t(view.width) * view.height, 0u);
  for (const glm::dvec2& p : points) {
    const glm::dvec2 q = view.to_image(p);
    if (!(q.x >= 0.0 && q.y >= 0.0 && q.x < view.width && q.y < view.height)) continue;
    ++counts[std::size_t(q.y) * view.width + std::size_t(q.x)];
  }
  const unsigned most = *std::max_element(counts.begin(), counts.end());
  meshing::Raster density(view.width, view.height, 1);
  const double scale = most > 0 ? 1.0 / std::log1p(double(most)) : 0.0;
  for (std::size_t i = 0; i < counts.size(); ++i)
    density.values[i] = float(std::log1p(double(counts[i])) * scale);
  return density;
}

meshing::Raster ink_image(const meshing::Raster& density, glm::dvec3 ink, glm::dvec3 paper) {
  meshing::Raster image(density.width, density.height, 3);
  for (int y = 0; y < density.height; ++y) {
    for (int x = 0; x < density.width; ++x) {
      // Mixed in linear light: even one point shows as nearly full ink.
      const double d = density.at(x, y);
      const double t = d > 0.0 ? 0.85 + 0.15 * d : 0.0;
      for (int c = 0; c < 3; ++c) image.at(x, y, c) = float(paper[c] + t * (ink[c] - paper[c]));
    }
  }
  return image;
}

}  // namespace sightline::fractals
