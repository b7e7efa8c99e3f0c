// The peers of sightline's z-buffer and ray caster, in the same run and on
// the same diamond-square terrain and 1920 x 1080 perspective view as
// sightline_hidden_surface_bench: Mesa's llvmpipe through OSMesa (2
// threads, vertex buffer objects, fixed-function diffuse lighting, depth
// test; a frame ends with glFinish) and Embree 3 (SAH build with 2 threads,
// rtcIntersect1 per pixel over 2 TBB threads, the pixels taken in the same
// 16 x 16 tiles and order as sightline's ray caster takes them, into the
// same visibility buffer of triangles and depths).
// sightline's own hierarchy is built and traced beside Embree's in this run
// (Sightline*), on the same triangles and rays, so that the two can be
// compared pair by pair; each is repeated three times and reported by its
// median.
#include <benchmark/benchmark.h>

#include <array>
#include <cstdlib>
#include <map>
#include <memory>
#include <vector>

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "meshing/polyhedron.h"
#include "tests/support/terrain.h"
#include "visibility/bvh.h"
#include "visibility/pixel_tiles.h"
#include "visibility/ray_casting.h"
#include "visibility/visibility_buffer.h"

namespace {

using namespace sightline;

// The terrain as flat arrays: float positions and normals, triangle indices;
// and as the double-precision triangles sightline's hierarchy takes.
struct Arrays {
  std::vector<float> positions, normals;
  std::vector<unsigned> indices;
  std::vector<std::array<glm::dvec3, 3>> triangles;
  visibility::View view;
};

const Arrays& terrain(int level) {
  static std::map<int, std::unique_ptr<Arrays>> cache;
  auto& a = cache[level];
  if (!a) {
    a = std::make_unique<Arrays>();
    const meshing::Polyhedron mesh = test::diamond_square_terrain(level);
    for (auto v : mesh.vertices()) {
      const auto p = mesh.point(v);
      const auto n = mesh.normal(v);
      a->positions.insert(a->positions.end(), {float(p[0]), float(p[1]), float(p[2])});
      a->normals.insert(a->normals.end(), {float(n[0]), float(n[1]), float(n[2])});
    }
    for (auto f : mesh.faces()) {
      std::array<glm::dvec3, 3> t;
      int i = 0;
      for (auto v : f.vertices()) {
        a->indices.push_back(static_cast<unsigned>(v.idx()));
        if (i < 3) t[i++] = meshing::to_glm(mesh.point(v));
      }
      a->triangles.push_back(t);
    }
    a->view = visibility::make_view(test::terrain_camera());
  }
  return *a;
}

template <class F>
F gl_function(const char* name) {
  return reinterpret_cast<F>(OSMesaGetProcAddress(name));
}

void LlvmpipeTerrain(benchmark::State& state) {
  const Arrays& a = terrain(static_cast<int>(state.range(0)));
  const int w = a.view.camera.width, h = a.view.camera.height;
  setenv("LP_NUM_THREADS", "2", 1);
  OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!context) {
    state.SkipWithError("OSMesaCreateContextExt failed");
    return;
  }
  std::vector<unsigned char> pixels(std::size_t(w) * h * 4);
  OSMesaMakeCurrent(context, pixels.data(), GL_UNSIGNED_BYTE, w, h);
  auto gen_buffers = gl_function<PFNGLGENBUFFERSPROC>("glGenBuffers");
  auto bind_buffer = gl_function<PFNGLBINDBUFFERPROC>("glBindBuffer");
  auto buffer_data = gl_function<PFNGLBUFFERDATAPROC>("glBufferData");
  GLuint buffers[3];
  gen_buffers(3, buffers);
  bind_buffer(GL_ARRAY_BUFFER, buffers[0]);
  buffer_data(GL_ARRAY_BUFFER, GLsizeiptr(a.positions.size() * 4), a.positions.data(),
              GL_STATIC_DRAW);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, nullptr);
  bind_buffer(GL_ARRAY_BUFFER, buffers[1]);
  buffer_data(GL_ARRAY_BUFFER, GLsizeiptr(a.normals.size() * 4), a.normals.data(), GL_STATIC_DRAW);
  glEnableClientState(GL_NORMAL_ARRAY);
  glNormalPointer(GL_FLOAT, 0, nullptr);
  bind_buffer(GL_ELEMENT_ARRAY_BUFFER, buffers[2]);
  buffer_data(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(a.indices.size() * 4), a.indices.data(),
              GL_STATIC_DRAW);
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  const glm::mat4 projection =
      glm::perspective(glm::radians(float(a.view.camera.fov)), float(w) / h, 0.05f, 20.0f);
  glLoadMatrixf(glm::value_ptr(projection));
  glMatrixMode(GL_MODELVIEW);
  const glm::mat4 model_view(a.view.world_to_view);
  glLoadMatrixf(glm::value_ptr(model_view));
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const GLfloat direction[4] = {-0.5f, -0.6f, 0.6f, 0.0f}, white[4] = {0.85f, 0.85f, 0.85f, 1.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, direction);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
  glShadeModel(GL_SMOOTH);
  glClearColor(1, 1, 1, 1);
  for (auto _ : state) {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, GLsizei(a.indices.size()), GL_UNSIGNED_INT, nullptr);
    glFinish();
  }
  OSMesaDestroyContext(context);
  state.SetItemsProcessed(state.iterations() * std::int64_t(a.indices.size() / 3));
  state.counters["triangles"] = double(a.indices.size() / 3);
}
BENCHMARK(LlvmpipeTerrain)
    ->Arg(10)
    ->Arg(11)
    ->ArgName("level")
    ->MinTime(3.0)  // as sightline's frames: the first pays for fresh memory
    ->Unit(benchmark::kMillisecond);

// Embree's device: 2 threads, or the configuration in the environment's
// SIGHTLINE_EMBREE_CONFIG (for example "threads=2,verbose=2" for the
// statistics of its trees, "threads=2,tri_accel=bvh4.triangle4" for four
// children to a node).
RTCDevice embree_device() {
  const char* config = std::getenv("SIGHTLINE_EMBREE_CONFIG");
  return rtcNewDevice(config ? config : "threads=2");
}

RTCScene embree_scene(RTCDevice device, const Arrays& a) {
  RTCScene scene = rtcNewScene(device);
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                             a.positions.data(), 0, 3 * sizeof(float), a.positions.size() / 3);
  rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, a.indices.data(),
                             0, 3 * sizeof(unsigned), a.indices.size() / 3);
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(scene);
  return scene;
}

// The two terrains, each run three times and reported by its median, for
// the pairs of Embree and sightline measurements.
void paired(benchmark::internal::Benchmark* b) {
  b->Arg(7)->Arg(10)->Arg(11)->ArgName("level")->Repetitions(3)->ReportAggregatesOnly(true);
  b->Unit(benchmark::kMillisecond);
}

void EmbreeBuildTerrain(benchmark::State& state) {
  const Arrays& a = terrain(static_cast<int>(state.range(0)));
  RTCDevice device = embree_device();
  for (auto _ : state) rtcReleaseScene(embree_scene(device, a));
  rtcReleaseDevice(device);
  state.SetItemsProcessed(state.iterations() * std::int64_t(a.indices.size() / 3));
}
BENCHMARK(EmbreeBuildTerrain)->Apply(paired);

void SightlineBuildTerrain(benchmark::State& state) {
  const Arrays& a = terrain(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(visibility::Bvh(a.triangles).node_count());
  state.SetItemsProcessed(state.iterations() * std::int64_t(a.triangles.size()));
}
BENCHMARK(SightlineBuildTerrain)->Apply(paired);

void EmbreeTraceTerrain(benchmark::State& state) {
  const Arrays& a = terrain(static_cast<int>(state.range(0)));
  RTCDevice device = embree_device();
  RTCScene scene = embree_scene(device, a);
  const int w = a.view.camera.width, h = a.view.camera.height;
  for (auto _ : state) {
    // The same output as cast_rays: a visibility buffer of triangle indices
    // and the hit points' depths.
    visibility::VisibilityBuffer buffer(w, h);
    const visibility::PixelTiles tiles(w, h);
    tbb::parallel_for(tbb::blocked_range<int>(0, tiles.count(), 8), [&](const auto& range) {
      RTCIntersectContext context;
      rtcInitIntersectContext(&context);
      for (int i = range.begin(); i < range.end(); ++i) {
        const visibility::PixelTiles::Tile tile = tiles[i];
        for (int y = tile.y0; y < tile.y1; ++y)
          for (int x = tile.x0; x < tile.x1; ++x) {
            const visibility::Ray ray = visibility::pixel_ray(a.view, x + 0.5, y + 0.5);
            RTCRayHit rh{};
            rh.ray.org_x = float(ray.origin.x);
            rh.ray.org_y = float(ray.origin.y);
            rh.ray.org_z = float(ray.origin.z);
            rh.ray.dir_x = float(ray.direction.x);
            rh.ray.dir_y = float(ray.direction.y);
            rh.ray.dir_z = float(ray.direction.z);
            rh.ray.tnear = 0.0f;
            rh.ray.tfar = 1e30f;
            rh.ray.mask = 0xffffffffu;
            rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
            rtcIntersect1(scene, &context, &rh);
            if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
            const std::size_t k = buffer.index(x, y);
            buffer.triangle[k] = static_cast<std::int32_t>(rh.hit.primID);
            buffer.depth[k] =
                a.view.to_image(a.view.to_view(ray.origin + double(rh.ray.tfar) * ray.direction)).z;
          }
      }
    });
    benchmark::DoNotOptimize(buffer.triangle.data());
  }
  rtcReleaseScene(scene);
  rtcReleaseDevice(device);
  state.SetItemsProcessed(state.iterations() * std::int64_t(w) * h);
}
BENCHMARK(EmbreeTraceTerrain)->Apply(paired);

void SightlineTraceTerrain(benchmark::State& state) {
  const Arrays& a = terrain(static_cast<int>(state.range(0)));
  const visibility::Bvh bvh(a.triangles);
  visibility::SolverStats stats;
  for (auto _ : state) {
    stats = {};
    benchmark::DoNotOptimize(visibility::cast_rays(bvh, a.view, stats));
  }
  const double rays = double(a.view.camera.width) * a.view.camera.height;
  state.SetItemsProcessed(state.iterations() * std::int64_t(rays));
  state.counters["boxes_per_ray"] = double(stats.get("nodes")) / rays;
  state.counters["triangles_per_ray"] = double(stats.get("triangle_tests")) / rays;
  state.counters["hit_share"] = double(stats.get("hits")) / rays;
  state.counters["bytes_per_triangle"] = double(bvh.memory_bytes()) / double(bvh.triangle_count());
  state.counters["nodes_per_triangle"] = double(bvh.node_count()) / double(bvh.triangle_count());
  // The tree's quality, to set beside Embree's own figures (its device's
  // "verbose=2" prints them: there a leaf costs its blocks of 4 triangles).
  const visibility::Bvh::SahCost sah = bvh.sah_cost();
  state.counters["sah_nodes"] = sah.nodes;
  state.counters["sah_triangles"] = sah.triangles;
}
BENCHMARK(SightlineTraceTerrain)->Apply(paired);

}  // namespace

BENCHMARK_MAIN();
