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

#include "meshing/teapot.h"
#include "meshing/tessellate_surface.h"
#include "scene/compose.h"
#include "visibility/appel.h"
#include "visibility/framing.h"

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

// Smooth silhouettes: the teapot's feature lines (Appel, 800 x 600, the
// default framing) from a tessellation to 0.1 pixels in the image
// (hlr --tol-px 0.1, each patch by its distance from the eye) against a
// uniform grid fine enough for the same worst error in the image (the
// simplest correct alternative), each timed from tessellation to drawing.
// The worst error is measured at 9 points of every cell, in pixels.
namespace smooth {

struct Setup {
  visibility::View view;
  meshing::TessellationOptions adaptive, uniform;
  double adaptive_error = 0.0, uniform_error = 0.0;
};

double worst_error_px(const visibility::View& view, const meshing::TessellationOptions& options) {
  meshing::TessellationReport report;
  meshing::tessellate(meshing::teapot(), options, &report);
  const auto patches = meshing::teapot();
  auto image = [&](const glm::dvec3& p) { return glm::dvec2(view.to_image(view.to_view(p))); };
  double worst = 0.0;
  for (std::size_t k = 0; k < patches.size(); ++k) {
    const auto [nu, nv] = report.cells[k];
    for (int i = 0; i < nu; ++i)
      for (int j = 0; j < nv; ++j) {
        const double u0 = double(i) / nu, u1 = double(i + 1) / nu;
        const double v0 = double(j) / nv, v1 = double(j + 1) / nv;
        const glm::dvec3 c00 = patches[k].evaluate(u0, v0), c10 = patches[k].evaluate(u1, v0),
                         c11 = patches[k].evaluate(u1, v1), c01 = patches[k].evaluate(u0, v1);
        for (double a : {0.25, 0.5, 0.75})
          for (double b : {0.25, 0.5, 0.75}) {
            const glm::dvec3 facet =
                (1 - a) * (1 - b) * c00 + a * (1 - b) * c10 + a * b * c11 + (1 - a) * b * c01;
            const glm::dvec3 surface = patches[k].evaluate(u0 + a * (u1 - u0), v0 + b * (v1 - v0));
            worst = std::max(worst, glm::length(image(surface) - image(facet)));
          }
      }
  }
  return worst;
}

const Setup& setup() {
  static const Setup s = [] {
    Setup out;
    visibility::CameraRequest request;
    request.size = glm::ivec2(800, 600);
    core::Box3 box = meshing::bounding_box(meshing::tessellate(meshing::teapot()));
    out.view = visibility::make_view(visibility::frame_camera(request, box));
    out.adaptive.image = scene::image_tolerance(out.view, 0.1);
    out.adaptive_error = worst_error_px(out.view, out.adaptive);
    for (int n = 8; n <= 1024; n += std::max(1, n / 8)) {
      out.uniform.grid_u = out.uniform.grid_v = n;
      out.uniform_error = worst_error_px(out.view, out.uniform);
      if (out.uniform_error <= out.adaptive_error) break;
    }
    return out;
  }();
  return s;
}

void run(benchmark::State& state, const meshing::TessellationOptions& options, double error) {
  const Setup& s = setup();
  std::size_t faces = 0;
  for (auto _ : state) {
    const meshing::Polyhedron mesh = meshing::tessellate(meshing::teapot(), options);
    const auto drawing = visibility::draw_appel(mesh, s.view);
    faces = mesh.n_faces();
    benchmark::DoNotOptimize(drawing.stats.visible_length);
  }
  state.counters["faces"] = double(faces);
  state.counters["worst_px"] = error;
  state.counters["grid"] = options.grid_u;
}

}  // namespace smooth

void TeapotFeatureLinesAtATenthOfAPixel(benchmark::State& state) {
  smooth::run(state, smooth::setup().adaptive, smooth::setup().adaptive_error);
}
BENCHMARK(TeapotFeatureLinesAtATenthOfAPixel)->Unit(benchmark::kMillisecond);

void TeapotFeatureLinesOnAUniformGridOfTheSameError(benchmark::State& state) {
  smooth::run(state, smooth::setup().uniform, smooth::setup().uniform_error);
}
BENCHMARK(TeapotFeatureLinesOnAUniformGridOfTheSameError)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
