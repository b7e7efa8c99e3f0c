#pragma once

#include <glm/glm.hpp>

#include "fractals/plane_view.h"
#include "meshing/raster.h"

namespace sightline::fractals {

// The self-squaring map z -> z^2 + c, iterated until |z| > bailout.
struct EscapeOptions {
  int max_iterations = 1000;  // 1..10^7
  double bailout = 256.0;     // radius, at least 2
};

// The smooth (continuous) escape time of the orbit of z0 under z -> z^2 + c,
// with complex numbers as (real, imaginary): nu = n - log2(log|z_n| / log R),
// n the first step with |z_n| > R = bailout, so nu varies continuously across
// the bands of integer n (Linas Vepstas' renormalization). Returns -1 when the
// orbit stays within R for max_iterations steps (the point is taken as inside).
double smooth_escape(glm::dvec2 z0, glm::dvec2 c, const EscapeOptions& options);

// The Mandelbrot set over `view`: per pixel centre c, smooth_escape(0, c)
// (points in the main cardioid and the period-2 bulb are inside without
// iterating). One channel; -1 inside. Parallel over rows. Throws
// core::InputError for a bad view or options, or when pixels x iterations
// exceeds kMaxEscapeWork.
meshing::Raster mandelbrot(const PlaneView& view, const EscapeOptions& options = {});

// The filled Julia set of c over `view`: per pixel centre z, smooth_escape(z, c).
meshing::Raster julia(glm::dvec2 c, const PlaneView& view, const EscapeOptions& options = {});

enum class Palette { ultra, fire, gray };

// Colours escape values as RGB: escaping points along a cyclic palette, one
// key colour per 8 units of nu, blended in linear light; the inside black.
meshing::Raster colorize_escape(const meshing::Raster& escape, Palette palette);

// The most iterations one image may need (pixels x max_iterations).
constexpr double kMaxEscapeWork = 1e13;

// Throws core::InputError unless 1 <= max_iterations <= 10^7 and bailout is
// finite and at least 2.
void check_escape_options(const EscapeOptions& options);

}  // namespace sightline::fractals
