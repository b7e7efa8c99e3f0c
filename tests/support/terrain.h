#pragma once

// A stand-in for fractal terrain in the visibility tests and benchmarks until
// the fractals library provides fBm: a heightfield of summed octaves of
// randomly phased sines (roughness falling as 2^-0.8 per octave) over
// [-1, 1]^2 with z up, as a triangle mesh of 2 (n-1)^2 faces.
#include <cmath>
#include <random>
#include <vector>

#include "meshing/polyhedron.h"

namespace sightline::test {

inline meshing::Polyhedron sine_terrain(int n, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 6.283185307179586);
  struct Wave {
    double kx, ky, phase, amplitude;
  };
  std::vector<Wave> waves;
  double amplitude = 0.25, frequency = 1.5;
  for (int octave = 0; octave < 10; ++octave) {
    for (int k = 0; k < 3; ++k) {
      const double angle = u(rng);
      waves.push_back(
          {frequency * std::cos(angle), frequency * std::sin(angle), u(rng), amplitude});
    }
    amplitude *= std::pow(2.0, -0.8);
    frequency *= 2.0;
  }
  meshing::Polyhedron mesh;
  std::vector<meshing::Polyhedron::VertexHandle> v(static_cast<std::size_t>(n) * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = -1.0 + 2.0 * i / (n - 1), y = -1.0 + 2.0 * j / (n - 1);
      double z = 0.0;
      for (const auto& w : waves) z += w.amplitude * std::sin(w.kx * x + w.ky * y + w.phase);
      v[static_cast<std::size_t>(j) * n + i] = mesh.add_vertex({x, y, z});
    }
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const auto a = v[j * n + i], b = v[j * n + i + 1], c = v[(j + 1) * n + i + 1],
                 d = v[(j + 1) * n + i];
      mesh.add_face({a, b, c});
      mesh.add_face({a, c, d});
    }
  return mesh;
}

}  // namespace sightline::test
