// Mesh files: the format by extension, the readers (one file per format:
// obj_file, off_file, ply_file, stl_file), welding, and the writers. The
// readers are sightline's own rather than OpenMesh's, which accept
// out-of-range indices, drop NaN vertices silently, spin on short OFF files and
// allocate whatever a header promises. Each parser: 1. reads the header and
// checks every count against what the remaining bytes can hold; 2. reads
// vertices, refusing numbers that are malformed or not finite; 3. reads faces,
// refusing indices out of range and faces of fewer than 3 vertices; 4. refuses
// a file without faces. The polyhedron is then built by weld().
#include "meshing/mesh_file.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>

#include "core/atomic_write.h"
#include "core/input_error.h"
#include "core/input_file.h"
#include "core/progress.h"
#include "meshing/obj_file.h"
#include "meshing/off_file.h"
#include "meshing/ply_file.h"
#include "meshing/stl_file.h"

namespace sightline::meshing {

using core::InputError;

namespace {

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

}  // namespace

namespace {

std::optional<MeshFormat> find_mesh_format(const std::filesystem::path& path) {
  const std::string ext = core::lower_extension(path);
  if (ext == ".obj") return MeshFormat::obj;
  if (ext == ".off") return MeshFormat::off;
  if (ext == ".ply") return MeshFormat::ply;
  if (ext == ".stl") return MeshFormat::stl;
  return std::nullopt;
}

}  // namespace

MeshFormat mesh_format(const std::filesystem::path& path) {
  if (const auto format = find_mesh_format(path)) return *format;
  throw core::InputError(path.string() + ": unknown mesh format '" + core::lower_extension(path) +
                         "'; mesh files end in .obj, .off, .ply or .stl");
}

bool is_mesh_path(const std::filesystem::path& path) {
  return find_mesh_format(path).has_value();
}

FaceSoup parse_mesh(std::string_view bytes, MeshFormat format, std::string_view source) {
  FaceSoup soup;
  switch (format) {
    case MeshFormat::obj:
      soup = parse_obj(bytes, source);
      break;
    case MeshFormat::off:
      soup = parse_off(bytes, source);
      break;
    case MeshFormat::ply:
      soup = parse_ply(bytes, source);
      break;
    case MeshFormat::stl:
      soup = parse_stl(bytes, source);
      break;
  }
  if (soup.faces.empty()) throw core::InputError(std::string(source) + ": the file holds no faces");
  return soup;
}

namespace {

// The polyhedron of a parsed soup (see mesh_from_bytes).
Polyhedron weld_mesh(FaceSoup soup, MeshFormat format, std::string_view source,
                     WeldReport* report) {
  WeldOptions options;
  options.orient = false;
  options.merge = format == MeshFormat::stl;  // STL repeats each corner per triangle
  WeldReport local;
  Polyhedron mesh = weld(std::move(soup), options, report ? report : &local);
  if (mesh.n_faces() == 0) {
    throw core::InputError(std::string(source) +
                           ": every face of the file is degenerate (no area)");
  }
  return mesh;
}

}  // namespace

Polyhedron mesh_from_bytes(std::string_view bytes, MeshFormat format, std::string_view source,
                           WeldReport* report) {
  return weld_mesh(parse_mesh(bytes, format, source), format, source, report);
}

Polyhedron read_mesh(const std::filesystem::path& path, WeldReport* report) {
  const MeshFormat format = mesh_format(path);
  FaceSoup soup;
  {
    const core::InputBytes bytes = core::map_input_file(path, "mesh");
    soup = parse_mesh(bytes.view(), format, path.string());
  }  // the file released before the weld builds the mesh
  return weld_mesh(std::move(soup), format, path.string(), report);
}

std::string format_mesh(const Polyhedron& mesh, MeshFormat format,
                        const MeshWriteOptions& options) {
  std::string out;
  const bool normals = mesh.has_vertex_normals();
  auto point = [&](auto v) { return mesh.point(v); };
  // Progress by the vertex and face lines or records written (STL: faces,
  // then triangles).
  const double elements = double(mesh.n_faces()) * (format == MeshFormat::stl ? 2 : 1) +
                          double(mesh.n_vertices()) * (format == MeshFormat::obj && normals ? 2
                                                       : format == MeshFormat::stl          ? 0
                                                                                            : 1);
  core::ProgressTask progress("writing the mesh", elements);
  std::size_t written = 0;
  constexpr std::size_t kReportEvery = 65536;
  const auto wrote = [&] {
    if (++written % kReportEvery == 0) progress.advance(kReportEvery);
  };
  switch (format) {
    case MeshFormat::obj:
      out += "# sightline\n";
      for (auto v : mesh.vertices()) {
        wrote();
        const auto p = point(v);
        out += "v " + number(p[0]) + " " + number(p[1]) + " " + number(p[2]) + "\n";
      }
      if (normals) {
        for (auto v : mesh.vertices()) {
          wrote();
          const auto n = mesh.normal(v);
          out += "vn " + number(n[0]) + " " + number(n[1]) + " " + number(n[2]) + "\n";
        }
      }
      for (auto f : mesh.faces()) {
        wrote();
        out += "f";
        for (auto v : f.vertices()) {
          const std::string i = std::to_string(v.idx() + 1);
          out += " " + (normals ? i + "//" + i : i);
        }
        out += "\n";
      }
      break;
    case MeshFormat::off:
      out += "OFF\n" + std::to_string(mesh.n_vertices()) + " " + std::to_string(mesh.n_faces()) +
             " " + std::to_string(mesh.n_edges()) + "\n";
      for (auto v : mesh.vertices()) {
        wrote();
        const auto p = point(v);
        out += number(p[0]) + " " + number(p[1]) + " " + number(p[2]) + "\n";
      }
      for (auto f : mesh.faces()) {
        wrote();
        out += std::to_string(f.valence());
        for (auto v : f.vertices()) out += " " + std::to_string(v.idx());
        out += "\n";
      }
      break;
    case MeshFormat::ply: {
      const bool ascii = options.encoding == MeshEncoding::ascii;
      out += std::string("ply\nformat ") + (ascii ? "ascii" : "binary_little_endian") +
             " 1.0\ncomment sightline\nelement vertex " + std::to_string(mesh.n_vertices()) +
             "\nproperty double x\nproperty double y\nproperty double z\n";
      if (normals) out += "property double nx\nproperty double ny\nproperty double nz\n";
      out += "element face " + std::to_string(mesh.n_faces()) +
             "\nproperty list uchar int vertex_indices\nend_header\n";
      if (ascii) {
        for (auto v : mesh.vertices()) {
          wrote();
          const auto p = point(v);
          out += number(p[0]) + " " + number(p[1]) + " " + number(p[2]);
          if (normals) {
            const auto n = mesh.normal(v);
            out += " " + number(n[0]) + " " + number(n[1]) + " " + number(n[2]);
          }
          out += "\n";
        }
        for (auto f : mesh.faces()) {
          wrote();
          out += std::to_string(f.valence());
          for (auto v : f.vertices()) out += " " + std::to_string(v.idx());
          out += "\n";
        }
        break;
      }
      // Binary little-endian (the machine's order, checked at compile time).
      static_assert(std::endian::native == std::endian::little);
      std::size_t corners = 0;
      for (auto f : mesh.faces()) corners += f.valence();
      out.reserve(out.size() + mesh.n_vertices() * (normals ? 48 : 24) + mesh.n_faces() +
                  4 * corners);
      auto put = [&out](const void* data, std::size_t size) {
        out.append(static_cast<const char*>(data), size);
      };
      for (auto v : mesh.vertices()) {
        wrote();
        put(point(v).data(), 24);
        if (normals) put(mesh.normal(v).data(), 24);
      }
      for (auto f : mesh.faces()) {
        wrote();
        if (f.valence() > 255)
          throw core::InputError(
              "a face of " + std::to_string(f.valence()) +
              " vertices does not fit a PLY face (at most 255); write OBJ or OFF");
        const auto count = static_cast<std::uint8_t>(f.valence());
        put(&count, 1);
        for (auto v : f.vertices()) {
          const std::int32_t i = v.idx();
          put(&i, 4);
        }
      }
      break;
    }
    case MeshFormat::stl: {
      std::vector<std::array<OpenMesh::Vec3d, 3>> triangles;
      for (auto f : mesh.faces()) {
        wrote();
        std::vector<OpenMesh::Vec3d> p;
        for (auto v : f.vertices()) p.push_back(point(v));
        for (std::size_t i = 1; i + 1 < p.size(); ++i) triangles.push_back({p[0], p[i], p[i + 1]});
      }
      out.assign(80, '\0');
      std::memcpy(out.data(), "sightline binary STL", 20);
      auto put = [&out](const void* data, std::size_t size) {
        out.append(static_cast<const char*>(data), size);
      };
      const std::uint32_t count = static_cast<std::uint32_t>(triangles.size());
      put(&count, 4);
      for (const auto& tri : triangles) {
        wrote();
        const OpenMesh::Vec3d n = OpenMesh::cross(tri[1] - tri[0], tri[2] - tri[0]);
        const double length = n.norm();
        const float normal[3] = {static_cast<float>(length > 0 ? n[0] / length : 0),
                                 static_cast<float>(length > 0 ? n[1] / length : 0),
                                 static_cast<float>(length > 0 ? n[2] / length : 0)};
        put(normal, 12);
        for (const auto& p : tri) {
          const float xyz[3] = {static_cast<float>(p[0]), static_cast<float>(p[1]),
                                static_cast<float>(p[2])};
          put(xyz, 12);
        }
        const std::uint16_t attribute = 0;
        put(&attribute, 2);
      }
      break;
    }
  }
  return out;
}

void write_mesh(const Polyhedron& mesh, const std::filesystem::path& path,
                const MeshWriteOptions& options) {
  const MeshFormat format = mesh_format(path);
  core::atomic_write_text(path, format_mesh(mesh, format, options));
}

}  // namespace sightline::meshing
