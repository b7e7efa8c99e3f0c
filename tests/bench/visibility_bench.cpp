// Hidden-line throughput: Appel on terrain of 20k, 200k and 2M triangles and
// on the tessellated teapot, feature edges and all edges, perspective, 1024 x
// 1024 (items_per_second counts triangles). Baselines in the same run: the
// projection and indexing alone (ProjectOnly), and Roberts where it applies.
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <random>

#include "meshing/teapot.h"
#include "meshing/tessellate_surface.h"
#include "tests/support/scenes.h"
#include "tests/support/terrain.h"
#include "visibility/appel.h"
#include "visibility/roberts.h"

namespace {

using namespace sightline;

visibility::View terrain_view() {
  visibility::Camera c;
  c.eye = {1.6, -2.4, 1.4};
  c.target = {0.0, 0.0, 0.0};
  c.fov = 40.0;
  c.width = c.height = 1024;
  return visibility::make_view(c);
}

const meshing::Polyhedron& terrain(int n) {
  static std::map<int, meshing::Polyhedron> cache;
  auto it = cache.find(n);
  if (it == cache.end()) it = cache.emplace(n, test::fbm_terrain(n)).first;
  return it->second;
}

// Grid sides for 20k, 200k and 2M triangles: 2 (n-1)^2.
int side_for(std::int64_t triangles) {
  return static_cast<int>(std::lround(std::sqrt(triangles / 2.0))) + 1;
}

void report(benchmark::State& state, const meshing::Polyhedron& mesh,
            const visibility::LineDrawing& d) {
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(mesh.n_faces()));
  state.counters["triangles"] = static_cast<double>(mesh.n_faces());
  state.counters["edges"] = static_cast<double>(d.stats.edges_considered);
  state.counters["visible_px"] = d.stats.visible_length;
}

void TerrainAppel(benchmark::State& state) {
  const auto& mesh = terrain(side_for(state.range(0)));
  visibility::HlrOptions options;
  options.edges.all_edges = state.range(1) != 0;
  visibility::LineDrawing d;
  for (auto _ : state) d = visibility::draw_appel(mesh, terrain_view(), options);
  report(state, mesh, d);
}
BENCHMARK(TerrainAppel)
    ->ArgsProduct({{20000, 200000, 2000000}, {0, 1}})
    ->ArgNames({"triangles", "all_edges"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void TerrainProjectOnly(benchmark::State& state) {
  const auto& mesh = terrain(side_for(state.range(0)));
  for (auto _ : state) {
    const auto scene = visibility::project_scene(mesh, terrain_view());
    benchmark::DoNotOptimize(scene.triangles.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(mesh.n_faces()));
}
BENCHMARK(TerrainProjectOnly)
    ->Arg(20000)
    ->Arg(200000)
    ->Arg(2000000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void TeapotAppel(benchmark::State& state) {
  meshing::TessellationOptions t;
  t.grid_u = t.grid_v = static_cast<int>(state.range(0));
  const auto mesh = meshing::tessellate(meshing::teapot(), t);
  visibility::Camera c;
  c.eye = {9.0, -12.0, 7.0};
  c.target = {0.2, 0.0, 1.5};
  c.fov = 30.0;
  c.width = c.height = 1024;
  visibility::HlrOptions options;
  options.edges.all_edges = state.range(1) != 0;
  visibility::LineDrawing d;
  for (auto _ : state) d = visibility::draw_appel(mesh, visibility::make_view(c), options);
  report(state, mesh, d);
}
BENCHMARK(TeapotAppel)
    ->ArgsProduct({{8, 32}, {0, 1}})
    ->ArgNames({"grid", "all_edges"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Roberts against Appel on one convex scene: 200 random boxes, all edges.
void BoxesAppelVsRoberts(benchmark::State& state) {
  std::mt19937 rng(3);
  const meshing::Polyhedron mesh = test::random_boxes(rng, 200);
  visibility::Camera c;
  c.eye = {6.0, -8.0, 5.0};
  c.width = c.height = 1024;
  visibility::HlrOptions options;
  options.edges.all_edges = true;
  visibility::LineDrawing d;
  for (auto _ : state)
    d = state.range(0) ? visibility::draw_roberts(mesh, visibility::make_view(c), options)
                       : visibility::draw_appel(mesh, visibility::make_view(c), options);
  report(state, mesh, d);
}
BENCHMARK(BoxesAppelVsRoberts)->Arg(0)->Arg(1)->ArgName("roberts")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
