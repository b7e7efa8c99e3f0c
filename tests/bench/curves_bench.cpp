// Curve evaluation and sampling throughput. Points per second are reported as
// items_per_second. Baselines in the same run: the sum of every blending
// function from the Cox-de Boor table (the textbook definition) and de Boor
// with a fresh binary search per point.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>

#include "curves/bezier_curve.h"
#include "curves/bspline_curve.h"
#include "curves/cox_de_boor.h"
#include "curves/sampling.h"

namespace {

using namespace sightline::curves;

template <glm::length_t N>
std::vector<glm::vec<N, double>> points(int count, unsigned seed = 1) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> coordinate(-1, 1);
  std::vector<glm::vec<N, double>> result(count);
  for (auto& p : result) {
    for (glm::length_t c = 0; c < N; ++c) p[c] = coordinate(rng);
  }
  return result;
}

std::vector<double> parameters(double a, double b, int count, bool sorted) {
  std::vector<double> us(count);
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> uniform(a, b);
  for (auto& u : us) u = uniform(rng);
  if (sorted) std::sort(us.begin(), us.end());
  return us;
}

constexpr int kBatch = 4096;

template <glm::length_t N, int Degree>
void BezierEvaluate(benchmark::State& state) {
  const BezierCurve<N> curve(points<N>(Degree + 1));
  const auto us = parameters(0, 1, kBatch, false);
  for (auto _ : state) {
    for (double u : us) benchmark::DoNotOptimize(curve.evaluate(u));
  }
  state.SetItemsProcessed(state.iterations() * kBatch);
}
BENCHMARK(BezierEvaluate<2, 3>);
BENCHMARK(BezierEvaluate<3, 3>);
BENCHMARK(BezierEvaluate<2, 7>);
BENCHMARK(BezierEvaluate<3, 7>);

template <glm::length_t N, int Order>
BSplineCurve<N> curve_of(int count) {
  return BSplineCurve<N>(points<N>(count), KnotVector::open(count, Order));
}

// Sorted parameters through the batch call (span search with a hint).
template <glm::length_t N, int Order>
void BSplineSorted(benchmark::State& state) {
  const auto curve = curve_of<N, Order>(static_cast<int>(state.range(0)));
  const auto [a, b] = curve.domain();
  const auto us = parameters(a, b, kBatch, true);
  std::vector<glm::vec<N, double>> out(kBatch);
  for (auto _ : state) {
    curve.evaluate(us, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * kBatch);
}
BENCHMARK(BSplineSorted<2, 4>)->Arg(100)->Arg(1000);
BENCHMARK(BSplineSorted<3, 4>)->Arg(100)->Arg(1000);
BENCHMARK(BSplineSorted<2, 8>)->Arg(100)->Arg(1000);
BENCHMARK(BSplineSorted<3, 8>)->Arg(100)->Arg(1000);

// Random parameters, one call each (binary search per point).
template <glm::length_t N, int Order>
void BSplineRandom(benchmark::State& state) {
  const auto curve = curve_of<N, Order>(static_cast<int>(state.range(0)));
  const auto [a, b] = curve.domain();
  const auto us = parameters(a, b, kBatch, false);
  for (auto _ : state) {
    for (double u : us) benchmark::DoNotOptimize(curve.evaluate(u));
  }
  state.SetItemsProcessed(state.iterations() * kBatch);
}
BENCHMARK(BSplineRandom<3, 4>)->Arg(100)->Arg(1000);
BENCHMARK(BSplineRandom<3, 8>)->Arg(100);

// The same sorted parameters, one call each: what the hint saves.
void BSplineSortedSingleCalls(benchmark::State& state) {
  const auto curve = curve_of<3, 4>(static_cast<int>(state.range(0)));
  const auto [a, b] = curve.domain();
  const auto us = parameters(a, b, kBatch, true);
  for (auto _ : state) {
    for (double u : us) benchmark::DoNotOptimize(curve.evaluate(u));
  }
  state.SetItemsProcessed(state.iterations() * kBatch);
}
BENCHMARK(BSplineSortedSingleCalls)->Arg(100)->Arg(1000);

void BSplineDerivatives(benchmark::State& state) {
  const auto curve = curve_of<3, 4>(static_cast<int>(state.range(0)));
  const auto [a, b] = curve.domain();
  const auto us = parameters(a, b, kBatch, false);
  glm::dvec3 out[3];
  for (auto _ : state) {
    for (double u : us) {
      curve.derivatives(u, out);
      benchmark::DoNotOptimize(out);
    }
  }
  state.SetItemsProcessed(state.iterations() * kBatch);
}
BENCHMARK(BSplineDerivatives)->Arg(100)->Arg(1000);

// Baseline: the textbook sum over all n+1 Cox-de Boor blending functions.
void BSplineCoxDeBoorSum(benchmark::State& state) {
  const auto curve = curve_of<3, 4>(static_cast<int>(state.range(0)));
  const auto [a, b] = curve.domain();
  const auto us = parameters(a, b, 256, false);
  for (auto _ : state) {
    for (double u : us) {
      const auto levels = cox_de_boor(curve.knots(), u);
      glm::dvec3 p(0.0);
      for (std::size_t k = 0; k < curve.points().size(); ++k) p += levels[3][k] * curve.points()[k];
      benchmark::DoNotOptimize(p);
    }
  }
  state.SetItemsProcessed(state.iterations() * 256);
}
BENCHMARK(BSplineCoxDeBoorSum)->Arg(100);

void AdaptiveSampling(benchmark::State& state) {
  const auto curve = curve_of<3, 4>(100);
  const double tolerance = 1e-4;
  std::size_t samples = 0;
  for (auto _ : state) {
    const auto result = sample_adaptive(curve, tolerance);
    samples = result.size();
    benchmark::DoNotOptimize(result.data());
  }
  state.counters["samples"] = static_cast<double>(samples);
  state.SetItemsProcessed(state.iterations() * samples);
}
BENCHMARK(AdaptiveSampling);

// Baseline: uniform sampling with as many samples as the adaptive result.
void UniformSamplingSameCount(benchmark::State& state) {
  const auto curve = curve_of<3, 4>(100);
  const int count = static_cast<int>(sample_adaptive(curve, 1e-4).size());
  for (auto _ : state) {
    const auto result = sample_uniform(curve, count);
    benchmark::DoNotOptimize(result.data());
  }
  state.SetItemsProcessed(state.iterations() * count);
}
BENCHMARK(UniformSamplingSameCount);

}  // namespace

BENCHMARK_MAIN();
