// Tessellation throughput: triangles per second (items_per_second counts the
// triangles of the result, a quad as two). Baseline in the same run: the bare
// surface evaluations of the same grid, without normals, welding or mesh
// (TeapotEvaluationOnly counts points, not triangles). Heightfield reading at
// the end.
#include <benchmark/benchmark.h>
#include <OpenMesh/Core/IO/MeshIO.hh>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>

#include "meshing/heightfield.h"
#include "meshing/mesh_file.h"
#include "meshing/raster.h"
#include "meshing/teapot.h"
#include "meshing/tessellate_surface.h"

namespace {

using namespace sightline;

std::size_t triangles(const meshing::Polyhedron& mesh) {
  std::size_t count = 0;
  for (auto f : mesh.faces()) count += f.valence() - 2;
  return count;
}

// Tessellates `surface` (patches or a B-spline surface) once per iteration.
template <typename Surface>
void measure(benchmark::State& state, const Surface& surface,
             const meshing::TessellationOptions& options) {
  std::size_t count = 0;
  for (auto _ : state) {
    const auto mesh = meshing::tessellate(surface, options);
    count = triangles(mesh);
    benchmark::DoNotOptimize(count);
  }
  state.SetItemsProcessed(state.iterations() * count);
  state.counters["triangles"] = static_cast<double>(count);
}

void TeapotUniform(benchmark::State& state) {
  meshing::TessellationOptions options;
  options.grid_u = options.grid_v = static_cast<int>(state.range(0));
  measure(state, meshing::teapot(), options);
}
BENCHMARK(TeapotUniform)->Arg(8)->Arg(32)->Unit(benchmark::kMillisecond);

void TeapotEvaluationOnly(benchmark::State& state) {
  const auto patches = meshing::teapot();
  const int n = static_cast<int>(state.range(0));
  for (auto _ : state) {
    for (const auto& patch : patches) {
      for (int i = 0; i <= n; ++i) {
        for (int j = 0; j <= n; ++j)
          benchmark::DoNotOptimize(patch.evaluate(double(i) / n, double(j) / n));
      }
    }
  }
  state.SetItemsProcessed(state.iterations() * 32 * (n + 1) * (n + 1));  // points
}
BENCHMARK(TeapotEvaluationOnly)->Arg(32)->Unit(benchmark::kMillisecond);

void TeapotAdaptive(benchmark::State& state) {
  meshing::TessellationOptions options;
  options.tolerance = state.range(0) == 0 ? 0.01 : 0.001;
  measure(state, meshing::teapot(), options);
}
BENCHMARK(TeapotAdaptive)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

curves::BSplineSurface large_surface(int n) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> height(-0.5, 0.5);
  std::vector<glm::dvec3> points;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) points.push_back({double(i), double(j), height(rng)});
  }
  return curves::BSplineSurface(curves::KnotVector::open(n, 4), curves::KnotVector::open(n, 4),
                                points);
}

void LargeBSplineUniform(benchmark::State& state) {
  meshing::TessellationOptions options;
  options.grid_u = options.grid_v = 4;
  measure(state, large_surface(100), options);
}
BENCHMARK(LargeBSplineUniform)->Unit(benchmark::kMillisecond);

void LargeBSplineAdaptive(benchmark::State& state) {
  meshing::TessellationOptions options;
  options.tolerance = 0.01;
  measure(state, large_surface(100), options);
}
BENCHMARK(LargeBSplineAdaptive)->Unit(benchmark::kMillisecond);

// Heightfield reading: a 2049 x 2049 16-bit image decoded from memory, in
// samples per second. TIFF strips are read a scanline at a time (OpenImageIO's
// many-scanline path trusts RowsPerStrip); PNG, the same samples through the
// whole-image read, is the comparison in the same run.
std::string encoded_heights(const char* extension) {
  constexpr int n = 2049;
  meshing::Raster heights(n, n, 1);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x)
      heights.values[std::size_t(y) * n + x] =
          float(0.5 + 0.25 * std::sin(x * 0.01) * std::cos(y * 0.013));
  const auto path =
      std::filesystem::temp_directory_path() / ("sightline_bench_heights" + std::string(extension));
  meshing::RasterWriteOptions options;
  options.format = meshing::SampleFormat::uint16;
  meshing::write_raster(heights, path, options);
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::filesystem::remove(path);
  return bytes;
}

void ReadHeightfield(benchmark::State& state, const char* extension) {
  const std::string bytes = encoded_heights(extension);
  std::size_t samples = 0;
  for (auto _ : state) {
    const auto file = meshing::raster_from_bytes(bytes, extension, "bench");
    samples = file.raster.values.size();
    benchmark::DoNotOptimize(file.raster.values.data());
  }
  state.SetItemsProcessed(state.iterations() * samples);
  state.counters["file_bytes"] = double(bytes.size());
}
BENCHMARK_CAPTURE(ReadHeightfield, tiff_strips, ".tif")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(ReadHeightfield, png, ".png")->Unit(benchmark::kMillisecond);

// Reading meshes from memory (the file's bytes already read), against the
// bytes per second of the file: an fBm-like grid of 1025^2 vertices (2.1M
// triangles) as ASCII PLY, OBJ and binary PLY; parse alone (parse_mesh) and
// parse with the polyhedron built (mesh_from_bytes).
const meshing::Polyhedron& grid_mesh() {
  static const meshing::Polyhedron mesh = [] {
    meshing::Raster heights(1025, 1025, 1);
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(0.0f, 0.1f);
    for (float& v : heights.values) v = u(rng);
    return meshing::heightfield_mesh(heights);
  }();
  return mesh;
}

void ReadMesh(benchmark::State& state, meshing::MeshFormat format, meshing::MeshEncoding encoding,
              bool build) {
  meshing::MeshWriteOptions options;
  options.encoding = encoding;
  const std::string bytes = meshing::format_mesh(grid_mesh(), format, options);
  for (auto _ : state) {
    if (build)
      benchmark::DoNotOptimize(meshing::mesh_from_bytes(bytes, format, "bench").n_faces());
    else
      benchmark::DoNotOptimize(meshing::parse_mesh(bytes, format, "bench").faces.size());
  }
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(bytes.size()));
  state.counters["file_MB"] = bytes.size() / 1e6;
}
BENCHMARK_CAPTURE(ReadMesh, ply_ascii_parse, meshing::MeshFormat::ply, meshing::MeshEncoding::ascii,
                  false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(ReadMesh, ply_ascii_build, meshing::MeshFormat::ply, meshing::MeshEncoding::ascii,
                  true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(ReadMesh, obj_parse, meshing::MeshFormat::obj, meshing::MeshEncoding::ascii,
                  false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(ReadMesh, ply_binary_parse, meshing::MeshFormat::ply,
                  meshing::MeshEncoding::binary, false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(ReadMesh, ply_binary_build, meshing::MeshFormat::ply,
                  meshing::MeshEncoding::binary, true)
    ->Unit(benchmark::kMillisecond);

// Loading a mesh file from the page cache into a polyhedron, in bytes of the
// file per second: sightline's read_mesh (mapped, parsed, welded with the
// halfedges written directly) against the peer, OpenMesh's own reader
// (OpenMesh::IO::read_mesh, which skips the checks of every index and number).
void LoadMeshFile(benchmark::State& state, const char* name, meshing::MeshEncoding encoding,
                  bool openmesh) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / name;
  if (!std::filesystem::exists(path)) {
    meshing::MeshWriteOptions options;
    options.encoding = encoding;
    meshing::write_mesh(grid_mesh(), path, options);
  }
  for (auto _ : state) {
    if (openmesh) {
      meshing::Polyhedron mesh;
      if (!OpenMesh::IO::read_mesh(mesh, path.string())) state.SkipWithError("OpenMesh failed");
      benchmark::DoNotOptimize(mesh.n_faces());
    } else {
      benchmark::DoNotOptimize(meshing::read_mesh(path).n_faces());
    }
  }
  const auto bytes = std::filesystem::file_size(path);
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(bytes));
  state.counters["file_MB"] = bytes / 1e6;
}
BENCHMARK_CAPTURE(LoadMeshFile, ply_ascii, "sightline_bench_text.ply", meshing::MeshEncoding::ascii,
                  false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(LoadMeshFile, ply_ascii_openmesh, "sightline_bench_text.ply",
                  meshing::MeshEncoding::ascii, true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(LoadMeshFile, ply_binary, "sightline_bench_binary.ply",
                  meshing::MeshEncoding::binary, false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(LoadMeshFile, ply_binary_openmesh, "sightline_bench_binary.ply",
                  meshing::MeshEncoding::binary, true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(LoadMeshFile, obj, "sightline_bench.obj", meshing::MeshEncoding::ascii, false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(LoadMeshFile, obj_openmesh, "sightline_bench.obj", meshing::MeshEncoding::ascii,
                  true)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
