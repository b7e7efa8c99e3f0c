// Fractal generation throughput. items_per_second counts samples (terrain,
// clouds) or pixels (escape time). Baselines in the same run: each generator
// on one thread (tbb::global_control), and for the Mandelbrot set the plain
// std::complex escape loop with integer counts, no interior test and no
// smoothing, the simplest correct alternative.
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <complex>
#include <memory>

#include "fractals/clouds.h"
#include "fractals/escape_time.h"
#include "fractals/fbm_noise.h"
#include "fractals/fractal_tree.h"
#include "fractals/ifs.h"
#include "fractals/midpoint_displacement.h"
#include "meshing/heightfield.h"

namespace {

using namespace sightline;

// At most `threads` threads while the result lives (0: all of them).
std::unique_ptr<tbb::global_control> thread_limit(std::int64_t threads) {
  return std::make_unique<tbb::global_control>(
      tbb::global_control::max_allowed_parallelism,
      threads ? std::size_t(threads) : std::size_t(tbb::this_task_arena::max_concurrency()));
}

// range(0): levels (1025 = 2^10 + 1, 4097 = 2^12 + 1); range(1): threads (0 all).
void DiamondSquare(benchmark::State& state) {
  const int levels = int(state.range(0));
  const auto limit = thread_limit(state.range(1));
  for (auto _ : state) benchmark::DoNotOptimize(fractals::diamond_square(levels).values.data());
  const double n = (1 << levels) + 1;
  state.SetItemsProcessed(std::int64_t(state.iterations() * n * n));
  state.counters["side"] = n;
}
BENCHMARK(DiamondSquare)
    ->Args({10, 0})
    ->Args({10, 1})
    ->Args({12, 0})
    ->Unit(benchmark::kMillisecond);

void FbmNoiseTerrain(benchmark::State& state) {
  const int n = int(state.range(0));
  const auto limit = thread_limit(state.range(1));
  const fractals::NoiseOptions options{{0.8, 0.5, 1}, 0.5, 0};
  for (auto _ : state)
    benchmark::DoNotOptimize(fractals::fbm_noise_heightfield(options, {}, n, n).values.data());
  state.SetItemsProcessed(std::int64_t(state.iterations()) * n * n);
  state.counters["octaves"] = fractals::noise_octaves(options, 2.0 / (n - 1));
}
BENCHMARK(FbmNoiseTerrain)
    ->Args({1025, 0})
    ->Args({1025, 1})
    ->Args({4097, 0})
    ->Unit(benchmark::kMillisecond);

void TerrainMesh(benchmark::State& state) {
  const auto heights = fractals::diamond_square(int(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(meshing::heightfield_mesh(heights).n_faces());
  state.SetItemsProcessed(std::int64_t(state.iterations()) * heights.width * heights.height);
}
BENCHMARK(TerrainMesh)->Arg(10)->Unit(benchmark::kMillisecond);

const fractals::PlaneView kSeahorse{{-0.743, 0.131}, 0.01, 1920, 1080};

void Mandelbrot(benchmark::State& state) {
  const auto limit = thread_limit(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(fractals::mandelbrot(kSeahorse).values.data());
  state.SetItemsProcessed(std::int64_t(state.iterations()) * kSeahorse.width * kSeahorse.height);
}
BENCHMARK(Mandelbrot)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The textbook loop: std::complex, integer escape counts, one thread.
void MandelbrotStdComplexBaseline(benchmark::State& state) {
  const auto& view = kSeahorse;
  std::vector<int> counts(std::size_t(view.width) * view.height);
  for (auto _ : state) {
    for (int y = 0; y < view.height; ++y) {
      for (int x = 0; x < view.width; ++x) {
        const glm::dvec2 p = view.to_plane(x + 0.5, y + 0.5);
        const std::complex<double> c(p.x, p.y);
        std::complex<double> z = 0;
        int n = 0;
        while (n < 1000 && std::norm(z) <= 65536.0) z = z * z + c, ++n;
        counts[std::size_t(y) * view.width + x] = n;
      }
    }
    benchmark::DoNotOptimize(counts.data());
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * view.width * view.height);
}
BENCHMARK(MandelbrotStdComplexBaseline)->Unit(benchmark::kMillisecond);

void Clouds(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(fractals::clouds({}, {}, 1024, 1024).values.data());
  state.SetItemsProcessed(std::int64_t(state.iterations()) * 1024 * 1024);
}
BENCHMARK(Clouds)->Unit(benchmark::kMillisecond);

void ChaosGameFern(benchmark::State& state) {
  const auto fern = fractals::barnsley_fern();
  for (auto _ : state) benchmark::DoNotOptimize(fractals::ifs_random(fern, 1'000'000).data());
  state.SetItemsProcessed(std::int64_t(state.iterations()) * 1'000'000);
}
BENCHMARK(ChaosGameFern)->Unit(benchmark::kMillisecond);

void Tree(benchmark::State& state) {
  fractals::TreeOptions options;
  options.depth = int(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(fractals::fractal_tree(options).n_faces());
  state.SetItemsProcessed(std::int64_t(state.iterations() * fractals::tree_branch_count(options)));
}
BENCHMARK(Tree)->Arg(8)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
