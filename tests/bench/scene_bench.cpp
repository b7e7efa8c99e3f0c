// Composing scenes: N instances of one mesh file (a box) placed by
// translations and rotations, composed into one world mesh (items_per_second
// counts objects; compose time per object is its inverse), and the culling's
// effect on a hidden-line drawing when 90% of the objects lie outside the view
// (Appel, feature edges, 1024 x 768), against the same scene drawn whole.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/compose.h"
#include "visibility/appel.h"

namespace {

using namespace sightline;

const std::filesystem::path& box_file() {
  static const std::filesystem::path path = [] {
    const auto p = std::filesystem::temp_directory_path() / "sightline_bench_box.off";
    std::ofstream out(p);
    out << "OFF\n8 6 0\n-0.5 -0.5 0\n0.5 -0.5 0\n0.5 0.5 0\n-0.5 0.5 0\n-0.5 -0.5 1\n"
           "0.5 -0.5 1\n0.5 0.5 1\n-0.5 0.5 1\n4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n"
           "4 2 3 7 6\n4 3 0 4 7\n";
    return p;
  }();
  return path;
}

// N boxes on a square grid 2 units apart, each turned about z; with
// `visible_share` < 1, only that share of them stands in the view's corner
// and the rest far beyond its right edge.
scene::Scene boxes(int n, double visible_share) {
  scene::Scene s;
  const int side = static_cast<int>(std::ceil(std::sqrt(double(n))));
  const int in_view = static_cast<int>(visible_share * n);
  for (int i = 0; i < n; ++i) {
    scene::Node node;
    node.content = scene::MeshFile{box_file()};
    const double away = i < in_view ? 0.0 : 1e4;
    node.transform = glm::rotate(
        glm::translate(glm::dmat4(1.0), glm::dvec3(2.0 * (i % side) + away, 2.0 * (i / side), 0)),
        0.1 * i, glm::dvec3(0, 0, 1));
    s.objects.push_back(std::move(node));
  }
  return s;
}

void ComposeInstances(benchmark::State& state) {
  const scene::Scene s = boxes(static_cast<int>(state.range(0)), 1.0);
  for (auto _ : state) {
    const scene::Composition c = scene::compose(scene::place(s));
    benchmark::DoNotOptimize(c.world.mesh->n_faces());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(ComposeInstances)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

void HlrMostlyOutsideTheView(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const bool cull = state.range(1) != 0;
  const scene::PlacedScene placed = scene::place(boxes(n, 0.1));
  visibility::Camera camera;
  camera.eye = {-20, -30, 25};
  camera.target = {10, 10, 0};
  camera.width = 1024;
  camera.height = 768;
  const visibility::View view = visibility::make_view(camera);
  std::size_t culled = 0, edges = 0;
  for (auto _ : state) {
    const scene::Composition c = scene::compose(placed, cull ? &view : nullptr);
    const auto drawing = visibility::draw_appel(c.world, view);
    culled = c.objects_culled;
    edges = drawing.visible.size();
  }
  state.counters["objects_culled"] = static_cast<double>(culled);
  state.counters["visible_pieces"] = static_cast<double>(edges);
}
BENCHMARK(HlrMostlyOutsideTheView)
    ->ArgsProduct({{1000, 10000}, {0, 1}})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
