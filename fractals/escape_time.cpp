// The self-squaring fractals by escape time (Mandelbrot, "The Fractal Geometry
// of Nature", 1982; Peitgen and Richter, "The Beauty of Fractals", 1986):
//   1. per pixel, the orbit of z -> z^2 + c until |z| > R or the limit;
//   2. the smooth escape value nu = n - log2(log|z_n| / log R);
//   3. a cyclic palette over nu.
#include "fractals/escape_time.h"

#include <cmath>
#include <span>
#include <string>

#include <tbb/parallel_for.h>

#include "core/input_error.h"
#include "core/progress.h"
#include "fractals/iterate.h"

namespace sightline::fractals {

void check_escape_options(const EscapeOptions& options) {
  if (options.max_iterations < 1 || options.max_iterations > 10'000'000) {
    throw core::InputError("iterations " + std::to_string(options.max_iterations) +
                           " must be within 1..10000000");
  }
  if (!(std::isfinite(options.bailout) && options.bailout >= 2.0 && options.bailout < 1e150)) {
    throw core::InputError("bailout radius " + core::format_number(options.bailout) +
                           " must be at least 2 and below 1e150");
  }
}

double smooth_escape(glm::dvec2 z0, glm::dvec2 c, const EscapeOptions& options) {
  // 1. The orbit, in real arithmetic (std::complex multiplies through a NaN-safe
  // library call).
  const double r2 = options.bailout * options.bailout;
  glm::dvec2 z = z0;
  const int n = iterate_until(
      z, options.max_iterations,
      [c](glm::dvec2 w) { return glm::dvec2(w.x * w.x - w.y * w.y + c.x, 2.0 * w.x * w.y + c.y); },
      [r2](glm::dvec2 w) { return w.x * w.x + w.y * w.y > r2; });
  if (z.x * z.x + z.y * z.y <= r2) return -1.0;
  // 2. Smooth: log|z_n| / log R lies in (1, 2] when |z_{n-1}| <= R.
  const double ratio = 0.5 * std::log(z.x * z.x + z.y * z.y) / std::log(options.bailout);
  return std::max(0.0, n - std::log2(ratio));
}

namespace {

template <class Escape>
meshing::Raster escape_image(const PlaneView& view, const EscapeOptions& options, Escape escape) {
  check_plane_view(view);
  check_escape_options(options);
  const double work = double(view.width) * view.height * options.max_iterations;
  if (work > kMaxEscapeWork) {
    throw core::InputError(
        "image size " + std::to_string(view.width) + "x" + std::to_string(view.height) + " with " +
        std::to_string(options.max_iterations) + " iterations could take " +
        core::format_number(work) + " iterations; the limit is 1e13 (about an hour here)");
  }
  meshing::Raster image(view.width, view.height, 1);
  core::ProgressTask progress("escape time", view.height);
  tbb::parallel_for(0, view.height, [&](int y) {
    for (int x = 0; x < view.width; ++x)
      image.at(x, y) = float(escape(view.to_plane(x + 0.5, y + 0.5)));
    progress.advance();
  });
  return image;
}

}  // namespace

meshing::Raster mandelbrot(const PlaneView& view, const EscapeOptions& options) {
  return escape_image(view, options, [&](glm::dvec2 c) {
    // The main cardioid and the period-2 bulb never escape.
    const double x = c.x - 0.25, q = x * x + c.y * c.y;
    if (q * (q + x) <= 0.25 * c.y * c.y) return -1.0;
    if ((c.x + 1.0) * (c.x + 1.0) + c.y * c.y <= 1.0 / 16.0) return -1.0;
    return smooth_escape({0.0, 0.0}, c, options);
  });
}

meshing::Raster julia(glm::dvec2 c, const PlaneView& view, const EscapeOptions& options) {
  if (!std::isfinite(c.x) || !std::isfinite(c.y)) {
    throw core::InputError("Julia parameter c = " + core::format_number(c.x) + "," +
                           core::format_number(c.y) + " must be finite");
  }
  return escape_image(view, options, [&](glm::dvec2 z) { return smooth_escape(z, c, options); });
}

meshing::Raster colorize_escape(const meshing::Raster& escape, Palette palette) {
  // 3. Palettes as cyclic lists of sRGB key colours, blended in linear light.
  struct Key {
    double r, g, b;
  };
  static const Key ultra[] = {
      {0, 7, 100}, {32, 107, 203}, {237, 255, 255}, {255, 170, 0}, {0, 2, 0}};
  static const Key fire[] = {
      {10, 0, 0}, {180, 20, 0}, {255, 150, 0}, {255, 240, 160}, {120, 30, 0}};
  static const Key gray[] = {{20, 20, 20}, {235, 235, 235}};
  const std::span<const Key> keys = palette == Palette::ultra  ? std::span<const Key>(ultra)
                                    : palette == Palette::fire ? std::span<const Key>(fire)
                                                               : std::span<const Key>(gray);
  const int count = int(keys.size());
  auto linear = [](double srgb) {
    const double v = srgb / 255.0;
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
  };
  meshing::Raster image(escape.width, escape.height, 3);
  for (int y = 0; y < escape.height; ++y) {
    for (int x = 0; x < escape.width; ++x) {
      const double nu = escape.at(x, y);
      if (nu < 0.0) continue;     // inside: black
      const double t = nu / 8.0;  // one key colour per 8 iterations
      const double position = (t - std::floor(t / count) * count);
      const int k = int(position) % count;
      const double f = position - std::floor(position);
      const Key& a = keys[k];
      const Key& b = keys[(k + 1) % count];
      image.at(x, y, 0) = float(linear(a.r) + f * (linear(b.r) - linear(a.r)));
      image.at(x, y, 1) = float(linear(a.g) + f * (linear(b.g) - linear(a.g)));
      image.at(x, y, 2) = float(linear(a.b) + f * (linear(b.b) - linear(a.b)));
    }
  }
  return image;
}

}  // namespace sightline::fractals
