// Self-affine generators: the measured roughness (variogram slope) against
// 2H, reproducibility to the bit, infinite detail (zoomed windows agree with
// coarse ones octave by octave), clouds, and the terrain meshes' invariants.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "core/input_error.h"
#include "core/memory_budget.h"
#include "fractals/clouds.h"
#include "fractals/counter_hash.h"
#include "fractals/fbm_noise.h"
#include "fractals/midpoint_displacement.h"
#include "meshing/heightfield.h"
#include "meshing/mesh_stats.h"

namespace sightline::fractals {
namespace {

// The slope of log variogram against log lag, lags lo, 2 lo, ..., hi samples,
// along rows and columns.
double variogram_slope(const meshing::Raster& z, int lo, int hi) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (int lag = lo; lag <= hi; lag *= 2) {
    double sum = 0.0;
    long count = 0;
    for (int y = 0; y < z.height; ++y)
      for (int x = 0; x + lag < z.width; ++x, ++count)
        sum += std::pow(z.at(x + lag, y) - z.at(x, y), 2);
    for (int y = 0; y + lag < z.height; ++y)
      for (int x = 0; x < z.width; ++x, ++count) sum += std::pow(z.at(x, y + lag) - z.at(x, y), 2);
    const double lx = std::log(lag), ly = std::log(sum / count);
    sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly, ++n;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

TEST(CounterHash, BellHasZeroMeanAndUnitVariance) {
  double sum = 0.0, squares = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double b = bell(counter_hash(3, std::uint64_t(i)));
    sum += b;
    squares += b * b;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(squares / n, 1.0, 0.01);
  // Distinct values for distinct counters and seeds.
  EXPECT_NE(counter_hash(1, 2, 3, 4), counter_hash(1, 2, 4, 3));
  EXPECT_NE(counter_hash(1, 2), counter_hash(2, 2));
}

TEST(DiamondSquare, VariogramSlopeIsTwiceTheHurstExponent) {
  for (double hurst : {0.3, 0.5, 0.8}) {
    SCOPED_TRACE(hurst);
    double slope = 0.0;
    for (std::uint64_t seed = 1; seed <= 3; ++seed)
      slope += variogram_slope(diamond_square(9, {hurst, 0.5, seed}), 1, 64) / 3.0;
    EXPECT_NEAR(slope, 2.0 * hurst, 0.15);
  }
}

TEST(DiamondSquare, SameSeedGivesBitIdenticalHeightsWhateverTheThreads) {
  const auto a = diamond_square(8, {0.7, 0.5, 42});
  meshing::Raster b;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    b = diamond_square(8, {0.7, 0.5, 42});
  }
  ASSERT_EQ(a.width, 257);
  EXPECT_EQ(a.values, b.values);
  EXPECT_NE(a.values, diamond_square(8, {0.7, 0.5, 43}).values);
}

TEST(DiamondSquare, RefusesLevelsAndHurstOutOfRange) {
  EXPECT_THROW(diamond_square(0), core::InputError);
  EXPECT_THROW(diamond_square(kMaxDiamondSquareLevels + 1), core::InputError);
  EXPECT_THROW(diamond_square(4, {1.0, 0.5, 1}), core::InputError);
  EXPECT_THROW(diamond_square(4, {0.0, 0.5, 1}), core::InputError);
  EXPECT_THROW(diamond_square(4, {0.5, NAN, 1}), core::InputError);
}

TEST(FbmNoise, VariogramSlopeIsTwiceTheHurstExponent) {
  for (double hurst : {0.3, 0.5, 0.8}) {
    SCOPED_TRACE(hurst);
    double slope = 0.0;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const NoiseOptions options{{hurst, 0.5, seed}, 0.5, 0};
      slope += variogram_slope(fbm_noise_heightfield(options, {}, 513, 513), 4, 64) / 3.0;
    }
    EXPECT_NEAR(slope, 2.0 * hurst, 0.2);
  }
}

TEST(FbmNoise, GradientNoiseVanishesAtLatticePointsAndStaysBounded) {
  for (int i = -3; i <= 3; ++i)
    for (int j = -3; j <= 3; ++j) EXPECT_EQ(gradient_noise(5, {double(i), double(j)}), 0.0);
  double most = 0.0;
  for (int k = 0; k < 100000; ++k)
    most = std::max(most, std::abs(gradient_noise(5, {k * 0.0371, k * 0.0173})));
  EXPECT_LE(most, 1.0);
  EXPECT_GT(most, 0.3);
}

TEST(FbmNoise, ZoomedWindowAgreesWithTheCoarseTerrainAddingOnlyFinerOctaves) {
  // Given the terrain over [-1, 1]^2 at 17 x 17 samples and a window [0, 0.5]^2
  // at 65 x 65 (spacing 1/128, a sixteenth of the coarse one), with one seed.
  const NoiseOptions options{{0.7, 0.5, 9}, 0.5, 0};
  const Window zoom{{0.0, 0.0}, {0.5, 0.5}};
  const auto coarse = fbm_noise_heightfield(options, {}, 17, 17);
  const auto fine = fbm_noise_heightfield(options, zoom, 65, 65);
  const int coarse_octaves = noise_octaves(options, 2.0 / 16);
  const int fine_octaves = noise_octaves(options, 0.5 / 64);
  EXPECT_EQ(fine_octaves, coarse_octaves + 4);
  NoiseOptions limited = options;
  limited.octaves = coarse_octaves;
  const auto fine_limited = fbm_noise_heightfield(limited, zoom, 65, 65);
  // The finer octaves are small beside the terrain's relief.
  const auto [lo, hi] = std::minmax_element(coarse.values.begin(), coarse.values.end());
  const double relief = *hi - *lo;
  int coincident = 0;
  // Coarse sample (8 + i, 8 - j) lies at (i / 8, j / 8); fine sample (16 i, 64 - 16 j).
  for (int i = 0; i <= 4; ++i) {
    for (int j = 0; j <= 4; ++j, ++coincident) {
      const float c = coarse.at(8 + i, 8 - j);
      // Then the coarse octaves agree to the bit where the samples coincide ...
      EXPECT_EQ(fine_limited.at(16 * i, 64 - 16 * j), c);
      // ... and the zoom adds only the finer octaves' detail.
      EXPECT_LE(std::abs(fine.at(16 * i, 64 - 16 * j) - c), 0.2 * relief);
    }
  }
  EXPECT_EQ(coincident, 25);
  // The heightfield holds exactly the point-wise sums of fbm_noise.
  for (int i = 0; i < 17; ++i)
    for (int j = 0; j < 17; j += 4)
      EXPECT_EQ(coarse.at(i, j),
                float(fbm_noise(options, {-1.0 + i * 0.125, 1.0 - j * 0.125}, coarse_octaves)));
  // The zoom reveals detail the coarse samples do not hold.
  EXPECT_NE(fine.values, fine_limited.values);
}

TEST(FbmNoise, SameSeedGivesBitIdenticalHeightsWhateverTheThreads) {
  const NoiseOptions options{{0.6, 0.5, 3}, 1.0, 0};
  const auto a = fbm_noise_heightfield(options, {}, 200, 150);
  meshing::Raster b;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    b = fbm_noise_heightfield(options, {}, 200, 150);
  }
  EXPECT_EQ(a.values, b.values);
  EXPECT_THROW(fbm_noise_heightfield(options, {{0, 0}, {0, 1}}, 10, 10), core::InputError);
  EXPECT_THROW(fbm_noise_heightfield(options, {}, 1, 10), core::InputError);
}

TEST(Clouds, CoverFollowsTheThreshold) {
  CloudOptions options;
  auto cover = [&](double threshold) {
    options.threshold = threshold;
    const auto image = clouds(options, {}, 96, 64);
    // Blue channel: the sky's 0.78 is the bluest; cloud is 1 in every channel.
    double white = 0.0;
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 96; ++x) white += (image.at(x, y, 0) - 0.18f) / (1.0f - 0.18f);
    return white / (96 * 64);
  };
  const double low = cover(-1.0), middle = cover(0.0), high = cover(1.0);
  EXPECT_GT(low, middle);
  EXPECT_GT(middle, high);
  EXPECT_NEAR(middle, 0.5, 0.25);
  options.softness = 0.0;
  EXPECT_THROW(clouds(options, {}, 8, 8), core::InputError);
}

TEST(TerrainMesh, IsAManifoldDiscWithUpwardNormals) {
  const auto heights = diamond_square(6);
  const auto mesh = meshing::heightfield_mesh(heights);
  const auto stats = meshing::mesh_stats(mesh);
  EXPECT_EQ(stats.vertices, 65 * 65);
  EXPECT_EQ(stats.faces, 2 * 64 * 64);
  EXPECT_TRUE(stats.manifold);
  EXPECT_EQ(stats.components, 1);
  EXPECT_EQ(stats.boundary_loops, 1);
  EXPECT_EQ(stats.euler_characteristic, 1);
  for (auto f : mesh.faces()) EXPECT_GT(mesh.normal(f)[2], 0.0);
  for (auto v : mesh.vertices()) EXPECT_GT(mesh.normal(v)[2], 0.0);
  // At the default scale the terrain lies over [-1, 1]^2 with z = the height.
  const auto corner = mesh.point(OpenMesh::VertexHandle(0));
  EXPECT_EQ(corner[0], -1.0);
  EXPECT_EQ(corner[1], 1.0);
  EXPECT_EQ(corner[2], double(heights.at(0, 0)));
}

TEST(TerrainMesh, NormalsOfAPlaneAreExact) {
  // z = 0.5 x - 0.25 y over [-1, 1]^2 sampled 9 x 5: normal (-0.5, 0.25, 1) / |.|.
  meshing::Raster plane(9, 5, 1);
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 9; ++i) {
      const double x = -1.0 + 2.0 * i / 8, y = 1.0 - 2.0 * j / 4;
      plane.at(i, j) = float(0.5 * x - 0.25 * y);
    }
  const auto mesh = meshing::heightfield_mesh(plane);
  const OpenMesh::Vec3d expected = OpenMesh::Vec3d(-0.5, 0.25, 1.0).normalized();
  for (auto v : mesh.vertices()) EXPECT_NEAR((mesh.normal(v) - expected).norm(), 0.0, 1e-6);
  for (auto f : mesh.faces()) EXPECT_NEAR((mesh.normal(f) - expected).norm(), 0.0, 1e-6);
}

TEST(MemoryBudget, RefusesRequestsOverTheBudgetSayingHowMuch) {
  EXPECT_NO_THROW(core::check_memory("small", 1e6));
  try {
    core::check_memory("fractal terrain --size 65536", 1.6e12);
    FAIL();
  } catch (const core::InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("fractal terrain --size 65536 would take about 1490.1 GiB"),
              std::string::npos)
        << message;
  }
  EXPECT_LE(core::memory_budget_bytes(), std::uint64_t{8} << 30);
}

}  // namespace
}  // namespace sightline::fractals
