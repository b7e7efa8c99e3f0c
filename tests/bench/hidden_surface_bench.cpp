// Hidden-surface solvers: every solver on a 10k-triangle scene (the teapot)
// at 512 x 512; the z-buffer and the ray caster on diamond-square terrain of
// 2.1M and 8.4M triangles at 1920 x 1080, the scan line and Warnock beside
// the z-buffer on the 2.1M (items_per_second counts triangles, rays for the
// ray caster). The simplest correct alternative in the same run: the ray caster
// without its hierarchy is the z-buffer's loop turned inside out, so the brute-force baseline is
// the z-buffer itself; the projection and shading are timed beside the solve so that a whole frame
// can be compared with a GPU-style pipeline (sightline_peers_bench: Mesa's llvmpipe and Embree on
// the same terrain).
#include <benchmark/benchmark.h>

#include <map>
#include <memory>

#include "meshing/teapot.h"
#include "meshing/tessellate_surface.h"
#include "tests/support/terrain.h"
#include "visibility/bvh.h"
#include "visibility/ray_casting.h"
#include "visibility/render.h"
#include "visibility/solvers.h"
#include "visibility/z_buffer.h"

namespace {

using namespace sightline;

struct Prepared {
  meshing::Polyhedron mesh;
  visibility::View view;
  visibility::ProjectedScene scene;
  visibility::World world;  // the mesh, its components found once (as compose finds them)
};

visibility::ProjectedScene project(const meshing::Polyhedron& mesh, const visibility::View& view) {
  visibility::SceneOptions options;
  options.line_queries = false;
  return visibility::project_scene(mesh, view, options);
}

const Prepared& teapot_scene() {
  static const std::unique_ptr<Prepared> p = [] {
    auto q = std::make_unique<Prepared>();
    meshing::TessellationOptions t;
    t.grid_u = 12;
    t.grid_v = 13;
    q->mesh = meshing::tessellate(meshing::teapot(), t);
    visibility::Camera c;
    c.eye = {4.5, -6.5, 4.0};
    c.target = {0.2, 0.0, 1.4};
    c.fov = 38.0;
    c.width = c.height = 512;
    q->view = visibility::make_view(c);
    q->scene = project(q->mesh, q->view);
    return q;
  }();
  return *p;
}

const Prepared& terrain_scene(int level) {
  static std::map<int, std::unique_ptr<Prepared>> cache;
  auto& p = cache[level];
  if (!p) {
    p = std::make_unique<Prepared>();
    p->mesh = test::diamond_square_terrain(level);
    p->view = visibility::make_view(test::terrain_camera());
    p->scene = project(p->mesh, p->view);
    p->world = visibility::borrow_world(p->mesh);
    visibility::find_components(p->world);
  }
  return *p;
}

void Solver10k(benchmark::State& state) {
  const auto solver = visibility::hidden_surface_solvers()[state.range(0)];
  const Prepared& p = teapot_scene();
  double build = 0.0;
  for (auto _ : state) {
    visibility::SolverStats stats;
    benchmark::DoNotOptimize(solver.solve(p.scene, stats));
    build += stats.build_ms;
  }
  state.SetLabel(std::string(solver.name));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(p.scene.triangles.size()));
  state.counters["triangles"] = static_cast<double>(p.scene.triangles.size());
  state.counters["build_ms"] = build / static_cast<double>(state.iterations());
}
BENCHMARK(Solver10k)->DenseRange(0, 7)->Unit(benchmark::kMillisecond);

// The z-buffer alone (the solve of `render --stats`).
void ZBufferTerrain(benchmark::State& state) {
  const Prepared& p = terrain_scene(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    visibility::SolverStats stats;
    benchmark::DoNotOptimize(visibility::solve_z_buffer(p.scene, stats));
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(p.scene.triangles.size()));
  state.counters["triangles"] = static_cast<double>(p.scene.triangles.size());
}
BENCHMARK(ZBufferTerrain)->Arg(10)->Arg(11)->ArgName("level")->Unit(benchmark::kMillisecond);

// The image-space solvers that need no structure built first, on the same
// terrain: the z-buffer (the simplest correct alternative) beside Watkins'
// scan line and Warnock's subdivision, whose work grows with the triangles
// that reach each row or window.
void ImageSpaceTerrain(benchmark::State& state) {
  const char* const names[] = {"zbuffer", "scanline", "warnock"};
  const auto solver = visibility::find_solver(names[state.range(0)]);
  const Prepared& p = terrain_scene(static_cast<int>(state.range(1)));
  for (auto _ : state) {
    visibility::SolverStats stats;
    benchmark::DoNotOptimize(solver->solve(p.scene, stats));
  }
  state.SetLabel(std::string(solver->name));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(p.scene.triangles.size()));
}
BENCHMARK(ImageSpaceTerrain)
    ->ArgsProduct({{0, 1, 2}, {10}})
    ->ArgNames({"solver", "level"})
    ->Unit(benchmark::kMillisecond);

// A whole frame: projection (transform, near clip, planes), z-buffer and
// diffuse shading, as a GPU pipeline does it.
void ZBufferTerrainFrame(benchmark::State& state) {
  const Prepared& p = terrain_scene(static_cast<int>(state.range(0)));
  const auto zbuffer = visibility::hidden_surface_solvers()[0];
  double project = 0, solve = 0, shade = 0;
  for (auto _ : state) {
    const visibility::Rendering r = visibility::render(p.world, p.view, zbuffer);
    project += r.project_ms;
    solve += r.solve_ms;
    shade += r.shade_ms;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["project_ms"] = project / n;
  state.counters["solve_ms"] = solve / n;
  state.counters["shade_ms"] = shade / n;
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(p.mesh.n_faces()));
}
BENCHMARK(ZBufferTerrainFrame)
    ->Arg(10)
    ->Arg(11)
    ->ArgName("level")
    ->MinTime(3.0)  // frames after the first reuse their memory, as llvmpipe does
    ->Unit(benchmark::kMillisecond);

// The same frame antialiased with 4 x 4 subsamples a pixel: the A-buffer
// (fragments shaded once each) beside the z-buffer at 4 times the size
// box-filtered (supersampling, the simplest correct alternative).
void AntialiasedTerrainFrame(benchmark::State& state) {
  const Prepared& p = terrain_scene(static_cast<int>(state.range(1)));
  const auto solver = *visibility::find_solver(state.range(0) == 0 ? "abuffer" : "zbuffer");
  double project = 0, solve = 0, shade = 0;
  for (auto _ : state) {
    const visibility::Rendering r = visibility::render(p.world, p.view, solver, {}, 4);
    project += r.project_ms;
    solve += r.solve_ms;
    shade += r.shade_ms;
  }
  const double n = static_cast<double>(state.iterations());
  state.SetLabel(std::string(solver.name) + " S=4");
  state.counters["project_ms"] = project / n;
  state.counters["solve_ms"] = solve / n;
  state.counters["shade_ms"] = shade / n;
}
BENCHMARK(AntialiasedTerrainFrame)
    ->ArgsProduct({{0, 1}, {10}})
    ->ArgNames({"abuffer0_supersample1", "level"})
    ->MinTime(3.0)
    ->Unit(benchmark::kMillisecond);

// The z-buffer's frame with shadows from one sun: a shadow ray from every
// pixel seen, to compare with the ray caster's primary rays (RaycastTerrain)
// on the same view. The world's shadow hierarchy is built once, before the
// frames (as for every image of a world after its first), and its build
// reported apart.
void ShadowedTerrainFrame(benchmark::State& state) {
  const Prepared& p = terrain_scene(static_cast<int>(state.range(0)));
  const auto zbuffer = visibility::hidden_surface_solvers()[0];
  visibility::ShadingOptions shading;
  shading.lights = visibility::default_lights(p.view);
  shading.shadows = state.range(1) != 0;
  visibility::ShadeReport built;
  if (shading.shadows) {
    visibility::face_hierarchy(*p.world.mesh, &built);  // the first image's build, timed
    visibility::shadow_hierarchy(p.world);              // kept by the world for the frames
  }
  double shade = 0, rays = 0;
  for (auto _ : state) {
    const visibility::Rendering r = visibility::render(p.world, p.view, zbuffer, shading);
    shade += r.shade_ms;
    rays += double(r.shading.shadow_rays);
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["shade_ms"] = shade / n;
  state.counters["shadow_build_ms"] = built.shadow_build_ms;
  state.counters["shadow_rays"] = rays / n;
}
BENCHMARK(ShadowedTerrainFrame)
    ->ArgsProduct({{10}, {0, 1}})
    ->ArgNames({"level", "shadows"})
    ->MinTime(3.0)
    ->Unit(benchmark::kMillisecond);

std::vector<std::array<glm::dvec3, 3>> mesh_triangles(const meshing::Polyhedron& mesh) {
  std::vector<std::array<glm::dvec3, 3>> out;
  out.reserve(mesh.n_faces());
  for (auto f : mesh.faces()) {
    std::array<glm::dvec3, 3> t;
    int i = 0;
    for (auto v : f.vertices())
      if (i < 3) t[i++] = meshing::to_glm(mesh.point(v));
    out.push_back(t);
  }
  return out;
}

void BvhBuildTerrain(benchmark::State& state) {
  const Prepared& p = terrain_scene(static_cast<int>(state.range(0)));
  const auto triangles = mesh_triangles(p.mesh);
  std::size_t nodes = 0, bytes = 0;
  for (auto _ : state) {
    const visibility::Bvh bvh(triangles);
    nodes = bvh.node_count();
    bytes = bvh.memory_bytes();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(triangles.size()));
  state.counters["nodes"] = static_cast<double>(nodes);
  state.counters["memory_MiB"] = static_cast<double>(bytes) / (1024.0 * 1024.0);
}
BENCHMARK(BvhBuildTerrain)->Arg(10)->Arg(11)->ArgName("level")->Unit(benchmark::kMillisecond);

void RaycastTerrain(benchmark::State& state) {
  const Prepared& p = terrain_scene(static_cast<int>(state.range(0)));
  const visibility::Bvh bvh(mesh_triangles(p.mesh));
  visibility::SolverStats stats;
  for (auto _ : state) benchmark::DoNotOptimize(visibility::cast_rays(bvh, p.view, stats));
  const double rays = double(p.view.camera.width) * p.view.camera.height;
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(rays));
  state.counters["nodes_per_ray"] =
      static_cast<double>(stats.get("nodes")) / (rays * static_cast<double>(state.iterations()));
  state.counters["hits"] = static_cast<double>(stats.get("hits")) / state.iterations();
}
BENCHMARK(RaycastTerrain)->Arg(10)->Arg(11)->ArgName("level")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
