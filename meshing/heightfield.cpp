// Heightfields: rasters of heights as terrain meshes and as 16-bit or float
// image files.
#include "meshing/heightfield.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/input_error.h"
#include "core/input_file.h"
#include "core/progress.h"

namespace sightline::meshing {

namespace {

using core::format_number;
using core::InputError;

constexpr const char* kRangeTag = "sightline heightfield z range ";

void check_heights(const Raster& heights, std::string_view source) {
  const std::string where(source);
  if (heights.channels != 1) {
    throw core::InputError(where + ": a heightfield has one channel, not " +
                           std::to_string(heights.channels));
  }
  if (heights.width < 2 || heights.height < 2) {
    throw core::InputError(where + ": a heightfield needs at least 2 x 2 samples, not " +
                           std::to_string(heights.width) + " x " + std::to_string(heights.height));
  }
  for (int y = 0; y < heights.height; ++y) {
    for (int x = 0; x < heights.width; ++x) {
      if (!std::isfinite(heights.at(x, y))) {
        throw core::InputError(where + ": the height at column " + std::to_string(x) + ", row " +
                               std::to_string(y) + " is " + core::format_number(heights.at(x, y)) +
                               "; heights must be finite");
      }
    }
  }
}

}  // namespace

Polyhedron heightfield_mesh(const Raster& heights, const HeightfieldMeshOptions& options) {
  check_heights(heights, "heightfield");
  const glm::dvec3 s = options.scale;
  if (!(std::isfinite(s.x) && std::isfinite(s.y) && std::isfinite(s.z) && s.x > 0 && s.y > 0 &&
        s.z > 0 && std::isfinite(options.center.x) && std::isfinite(options.center.y))) {
    throw core::InputError("heightfield scale " + core::format_number(s.x) + "," +
                           core::format_number(s.y) + "," + core::format_number(s.z) +
                           " must be finite and positive");
  }
  const int w = heights.width, h = heights.height;
  const double dx = 2.0 * s.x / (w - 1), dy = 2.0 * s.y / (h - 1);
  auto z = [&](int i, int j) { return s.z * double(heights.at(i, j)); };
  Polyhedron mesh;
  reserve_polyhedron(mesh, std::size_t(w) * h, std::size_t(3) * w * h,
                     std::size_t(options.quads ? 1 : 2) * w * h);
  std::vector<Polyhedron::VertexHandle> vertices;
  vertices.reserve(std::size_t(w) * h);
  core::ProgressTask progress("heightfield mesh", 2.0 * h);  // rows of vertices, then of faces
  for (int j = 0; j < h; ++j, progress.advance()) {
    for (int i = 0; i < w; ++i) {
      const auto v = mesh.add_vertex(
          {options.center.x - s.x + dx * i, options.center.y + s.y - dy * j, z(i, j)});
      // Normal from the gradient of z(x, y); y runs opposite to the rows.
      const int i0 = std::max(i - 1, 0), i1 = std::min(i + 1, w - 1);
      const int j0 = std::max(j - 1, 0), j1 = std::min(j + 1, h - 1);
      const double dzdx = (z(i1, j) - z(i0, j)) / (dx * (i1 - i0));
      const double dzdy = (z(i, j0) - z(i, j1)) / (dy * (j1 - j0));
      mesh.set_normal(v, OpenMesh::Vec3d(-dzdx, -dzdy, 1.0).normalized());
      vertices.push_back(v);
    }
  }
  auto at = [&](int i, int j) { return vertices[std::size_t(j) * w + i]; };
  for (int j = 0; j + 1 < h; ++j, progress.advance()) {
    for (int i = 0; i + 1 < w; ++i) {
      // Counter-clockwise seen from above: top-left, bottom-left, bottom-right, top-right.
      const auto tl = at(i, j), bl = at(i, j + 1), br = at(i + 1, j + 1), tr = at(i + 1, j);
      if (options.quads) {
        mesh.add_face(tl, bl, br, tr);
      } else {
        mesh.add_face(tl, bl, br);
        mesh.add_face(tl, br, tr);
      }
    }
  }
  update_normals(mesh, NormalsToUpdate::faces);
  return mesh;
}

void write_heightfield(const Raster& heights, const std::filesystem::path& path) {
  check_raster_path(path);
  check_heights(heights, path.string());
  RasterWriteOptions options;
  if (core::lower_extension(path) == ".exr") {
    options.format = SampleFormat::float32;
    write_raster(heights, path, options);
    return;
  }
  const auto [lo, hi] = std::minmax_element(heights.values.begin(), heights.values.end());
  const float zmin = *lo, zmax = *hi;
  const float span = zmax > zmin ? zmax - zmin : 1.0f;
  Raster unit = heights;
  for (float& v : unit.values) v = (v - zmin) / span;
  char range[128];
  std::snprintf(range, sizeof range, "%s%.9g %.9g", kRangeTag, double(zmin), double(zmin + span));
  options.format = SampleFormat::uint16;
  options.description = range;
  write_raster(unit, path, options);
}

Raster heightfield_from_raster(const RasterFile& file, std::string_view source) {
  const Raster& image = file.raster;
  Raster heights(image.width, image.height, 1);
  const int colour =
      image.channels == 2 || image.channels == 4 ? image.channels - 1 : image.channels;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      float sum = 0.0f;
      for (int c = 0; c < colour; ++c) sum += image.at(x, y, c);
      heights.at(x, y) = sum / float(colour);
    }
  }
  double zmin = 0.0, zmax = 0.0;
  if (file.bits < 32 && file.description.rfind(kRangeTag, 0) == 0 &&
      std::sscanf(file.description.c_str() + std::char_traits<char>::length(kRangeTag), "%lf %lf",
                  &zmin, &zmax) == 2 &&
      std::isfinite(zmin) && std::isfinite(zmax) && zmax >= zmin) {
    for (float& v : heights.values) v = float(zmin + (zmax - zmin) * double(v));
  }
  check_heights(heights, source);
  return heights;
}

Raster read_heightfield(const std::filesystem::path& path) {
  return heightfield_from_raster(read_raster(path), path.string());
}

}  // namespace sightline::meshing
