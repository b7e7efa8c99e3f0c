// fBm by summed octaves of gradient noise: Perlin, "An image synthesizer",
// SIGGRAPH 1985 and "Improving noise", SIGGRAPH 2002; spectral synthesis of
// fBm as in Musgrave's procedural terrain (Ebert et al., "Texturing and
// Modeling", 1994).
//   1. per octave k: frequency f 2^k, amplitude a_0 2^(-kH), a hashed offset;
//   2. gradient noise: hashed gradients at the four lattice corners, faded;
//   3. the sum, sample by sample, rows in parallel.
#include "fractals/fbm_noise.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <tbb/parallel_for.h>

#include "core/input_error.h"
#include "core/progress.h"
#include "fractals/counter_hash.h"

namespace sightline::fractals {

namespace {

// The variance of gradient_noise over the plane, measured on a 3000 x 3000
// grid of spacing (0.137, 0.171): 0.06978.
constexpr double kNoiseVariance = 0.0698;

double fade(double t) {
  return t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
}

// Perlin's eight 2D gradients: the axes and the diagonals (unnormalized).
double gradient_dot(std::uint64_t bits, double x, double y) {
  switch (bits & 7u) {
    case 0:
      return x + y;
    case 1:
      return x - y;
    case 2:
      return -x + y;
    case 3:
      return -x - y;
    case 4:
      return x;
    case 5:
      return -x;
    case 6:
      return y;
    default:
      return -y;
  }
}

std::uint64_t lattice_bits(std::uint64_t seed, std::int64_t i, std::int64_t j) {
  return mix64(seed ^ (std::uint64_t(i) * 0x9e3779b97f4a7c15ULL) ^
               (std::uint64_t(j) * 0xc2b2ae3d27d4eb4fULL));
}

// The blend of the four corner gradients at (x, y) within the cell.
double blend(std::uint64_t b00, std::uint64_t b10, std::uint64_t b01, std::uint64_t b11, double x,
             double y) {
  const double n00 = gradient_dot(b00, x, y);
  const double n10 = gradient_dot(b10, x - 1.0, y);
  const double n01 = gradient_dot(b01, x, y - 1.0);
  const double n11 = gradient_dot(b11, x - 1.0, y - 1.0);
  const double u = fade(x), v = fade(y);
  const double bottom = n00 + u * (n10 - n00), top = n01 + u * (n11 - n01);
  return bottom + v * (top - bottom);
}

// The amplitude of octave 0 for the requested sigma (see NoiseOptions).
double base_amplitude(const FbmOptions& fbm) {
  return fbm.sigma * std::sqrt((1.0 - std::pow(2.0, -2.0 * fbm.hurst)) / (2.0 * kNoiseVariance));
}

struct Octave {
  std::uint64_t seed;
  glm::dvec2 offset;
  double frequency, amplitude;
};

// 1. Octaves: exact powers of two in frequency, so that zoomed windows line up;
// each with its own seed and offset (so that no lattice point is shared).
std::vector<Octave> make_octaves(const NoiseOptions& options, int count) {
  const double gain = std::pow(2.0, -options.fbm.hurst);
  std::vector<Octave> octaves;
  double amplitude = base_amplitude(options.fbm), frequency = options.frequency;
  for (int k = 0; k < count; ++k) {
    const std::uint64_t seed = counter_hash(options.fbm.seed, std::uint64_t(k));
    octaves.push_back({seed,
                       {unit_interval(counter_hash(seed, 1)) * 4096.0,
                        unit_interval(counter_hash(seed, 2)) * 4096.0},
                       frequency,
                       amplitude});
    amplitude *= gain;
    frequency *= 2.0;
  }
  return octaves;
}

double sum_octaves(const std::vector<Octave>& octaves, glm::dvec2 p) {
  double sum = 0.0;
  for (const Octave& octave : octaves)
    sum += octave.amplitude * gradient_noise(octave.seed, p * octave.frequency + octave.offset);
  return sum;
}

}  // namespace

double gradient_noise(std::uint64_t seed, glm::dvec2 p) {
  // Beyond 2^52 a double holds no fraction: the noise is 0 (and the cell index
  // below stays within 64 bits).
  if (!(std::abs(p.x) < 0x1.0p52 && std::abs(p.y) < 0x1.0p52)) return 0.0;
  // 2. The lattice cell, the corner gradients, the faded blend.
  const double fx = std::floor(p.x), fy = std::floor(p.y);
  const auto i = std::int64_t(fx), j = std::int64_t(fy);
  const double x = p.x - fx, y = p.y - fy;
  const std::uint64_t s = mix64(seed);
  return blend(lattice_bits(s, i, j), lattice_bits(s, i + 1, j), lattice_bits(s, i, j + 1),
               lattice_bits(s, i + 1, j + 1), x, y);
}

double fbm_noise(const NoiseOptions& options, glm::dvec2 p, int octaves) {
  return sum_octaves(make_octaves(options, octaves), p);
}

int noise_octaves(const NoiseOptions& options, double spacing) {
  if (options.octaves > 0) return options.octaves;
  int octaves = 1;
  double frequency = options.frequency;
  // Octave k + 1 has wavelength 1 / (2 frequency); keep it while it spans two samples.
  while (octaves < kMaxOctaves && 2.0 * frequency * 2.0 * spacing <= 1.0) {
    ++octaves;
    frequency *= 2.0;
  }
  return octaves;
}

void check_noise(const NoiseOptions& options, const Window& window, int columns, int rows) {
  using core::format_number;
  check_fbm_options(options.fbm);
  if (!(std::isfinite(options.frequency) && options.frequency > 0.0 && options.frequency < 1e12)) {
    throw core::InputError("noise frequency " + core::format_number(options.frequency) +
                           " must be positive and below 1e12");
  }
  if (options.octaves < 0 || options.octaves > kMaxOctaves) {
    throw core::InputError("octaves " + std::to_string(options.octaves) + " must be within 0.." +
                           std::to_string(kMaxOctaves) + " (0: automatic)");
  }
  const bool finite = std::isfinite(window.lo.x) && std::isfinite(window.lo.y) &&
                      std::isfinite(window.hi.x) && std::isfinite(window.hi.y);
  if (!finite || !(window.lo.x < window.hi.x && window.lo.y < window.hi.y) ||
      !(std::abs(window.lo.x) < 1e9 && std::abs(window.hi.x) < 1e9 && std::abs(window.lo.y) < 1e9 &&
        std::abs(window.hi.y) < 1e9)) {
    throw core::InputError(
        "window " + core::format_number(window.lo.x) + "," + core::format_number(window.lo.y) +
        "," + core::format_number(window.hi.x) + "," + core::format_number(window.hi.y) +
        " must be x0,y0,x1,y1 with x0 < x1, y0 < y1, all within +-1e9");
  }
  if (columns < 2 || rows < 2 || columns > meshing::kMaxRasterSide ||
      rows > meshing::kMaxRasterSide) {
    throw core::InputError("terrain size " + std::to_string(columns) + "x" + std::to_string(rows) +
                           " must be within 2..65536 a side");
  }
}

meshing::Raster fbm_noise_heightfield(const NoiseOptions& options, const Window& window,
                                      int columns, int rows) {
  check_noise(options, window, columns, rows);
  const double dx = (window.hi.x - window.lo.x) / (columns - 1);
  const double dy = (window.hi.y - window.lo.y) / (rows - 1);
  const int count = noise_octaves(options, std::min(dx, dy));
  // The finest octave's lattice coordinates must keep a fraction in double.
  const double reach = std::max(
      {std::abs(window.lo.x), std::abs(window.hi.x), std::abs(window.lo.y), std::abs(window.hi.y)});
  if (!((reach * options.frequency + 4096.0) * std::ldexp(1.0, count - 1) < 0x1.0p48)) {
    throw core::InputError("noise window " + core::format_number(window.lo.x) + "," +
                           core::format_number(window.lo.y) + "," +
                           core::format_number(window.hi.x) + "," +
                           core::format_number(window.hi.y) + " with " + std::to_string(count) +
                           " octaves is beyond double precision; use fewer octaves, a lower "
                           "frequency or a window nearer the origin");
  }
  const auto octaves = make_octaves(options, count);
  meshing::Raster heights(columns, rows, 1);
  // 3. Row by row, octave by octave: the same sums in the same order as
  // fbm_noise at each sample (x_i = lo.x + i dx exactly as any other window
  // computes it), with the four corner gradients hashed once per lattice cell.
  core::ProgressTask progress("fBm noise", rows);
  tbb::parallel_for(0, rows, [&](int j) {
    const double y = j == rows - 1 ? window.lo.y : window.hi.y - j * dy;
    std::vector<double> sum(std::size_t(columns), 0.0);
    for (const Octave& octave : octaves) {
      const double py = y * octave.frequency + octave.offset.y, fy = std::floor(py);
      const auto cj = std::int64_t(fy);
      const std::uint64_t s = mix64(octave.seed);
      std::int64_t cell = std::numeric_limits<std::int64_t>::min();
      std::uint64_t b00 = 0, b10 = 0, b01 = 0, b11 = 0;
      for (int i = 0; i < columns; ++i) {
        const double x = i == columns - 1 ? window.hi.x : window.lo.x + i * dx;
        const double px = x * octave.frequency + octave.offset.x, fx = std::floor(px);
        const auto ci = std::int64_t(fx);
        if (ci != cell) {
          cell = ci;
          b00 = lattice_bits(s, ci, cj), b10 = lattice_bits(s, ci + 1, cj);
          b01 = lattice_bits(s, ci, cj + 1), b11 = lattice_bits(s, ci + 1, cj + 1);
        }
        sum[std::size_t(i)] += octave.amplitude * blend(b00, b10, b01, b11, px - fx, py - fy);
      }
    }
    for (int i = 0; i < columns; ++i) heights.at(i, j) = float(sum[std::size_t(i)]);
    progress.advance();
  });
  return heights;
}

}  // namespace sightline::fractals
