#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "meshing/polyhedron.h"
#include "meshing/weld.h"

namespace sightline::meshing {

enum class MeshFormat { obj, off, ply, stl };

// The format named by a path's extension (.obj, .off, .ply, .stl, any case).
// Throws core::InputError for any other extension.
MeshFormat mesh_format(const std::filesystem::path& path);

// Whether the path's extension names a mesh format.
bool is_mesh_path(const std::filesystem::path& path);

// Parses a mesh file's contents into faces over points: OBJ (v and f lines;
// indices 1-based or negative), OFF (and COFF/NOFF), PLY (ascii and binary of
// both byte orders, any property types), STL (ascii and binary). Every count,
// index and number is checked before use, and every allocation is bounded by
// the size of the text. Throws core::InputError naming the source, the line
// (or byte offset) and what is wrong: a malformed or truncated file, an index
// out of range, a coordinate that is not finite, a count that the file cannot
// hold, or no faces at all.
FaceSoup parse_mesh(std::string_view bytes, MeshFormat format, std::string_view source);

// The polyhedron of a mesh file's bytes: parse_mesh, then weld as read_mesh
// describes. Throws core::InputError as parse_mesh does, and when no face is
// usable.
Polyhedron mesh_from_bytes(std::string_view bytes, MeshFormat format, std::string_view source,
                           WeldReport* report = nullptr);

// Reads a mesh file into a polyhedron: the vertices as the file gives them (STL
// triangles welded at shared corners), degenerate faces dropped, non-manifold
// spots split. Throws core::InputError as parse_mesh does, and when the file
// cannot be read or holds no usable face.
Polyhedron read_mesh(const std::filesystem::path& path, WeldReport* report = nullptr);

// How PLY files are written: binary little-endian (as MeshLab and Blender
// write them; the default) or ASCII text.
enum class MeshEncoding { binary, ascii };

struct MeshWriteOptions {
  MeshEncoding encoding = MeshEncoding::binary;  // PLY only
};

// The mesh in the format of the path's extension, through core::atomic_write:
// OBJ with vertex normals, OFF, PLY with normals (doubles; binary
// little-endian unless options ask for ASCII), binary STL (polygons fanned
// into triangles). Throws core::InputError when it cannot be written, or
// when a PLY face has more than 255 vertices.
void write_mesh(const Polyhedron& mesh, const std::filesystem::path& path,
                const MeshWriteOptions& options = {});

// The mesh as the bytes of a file of the given format.
std::string format_mesh(const Polyhedron& mesh, MeshFormat format,
                        const MeshWriteOptions& options = {});

}  // namespace sightline::meshing
