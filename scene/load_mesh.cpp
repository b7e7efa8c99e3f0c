#include "scene/load_mesh.h"

#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include "core/input_file.h"
#include "core/memory_budget.h"
#include "meshing/bezier_patch_file.h"
#include "meshing/heightfield.h"
#include "meshing/mesh_file.h"
#include "meshing/teapot.h"
#include "scene/surface_file.h"

namespace sightline::scene {

namespace {

// Appends the mesh of `b` to `a`, its vertices renumbered, and b's edges
// `b_edges` to `edges` (when given) with them.
void append(meshing::Polyhedron& a, const meshing::Polyhedron& b, const meshing::EdgeList& b_edges,
            meshing::EdgeList* edges) {
  const int first = static_cast<int>(a.n_vertices());
  if (edges)
    for (const auto& [x, y] : b_edges) edges->push_back({first + x, first + y});
  std::vector<meshing::Polyhedron::VertexHandle> map;
  for (auto v : b.vertices()) {
    auto w = a.add_vertex(b.point(v));
    a.set_normal(w, b.normal(v));
    map.push_back(w);
  }
  for (auto f : b.faces()) {
    std::vector<meshing::Polyhedron::VertexHandle> face;
    for (auto v : f.vertices()) face.push_back(map[v.idx()]);
    a.add_face(face);
  }
}

}  // namespace

meshing::Polyhedron load_mesh(const std::string& input, bool teapot,
                              const meshing::TessellationOptions& options) {
  meshing::TessellationReport report;
  if (teapot || input.empty()) return meshing::tessellate(meshing::teapot(), options, &report);
  const std::string ext = core::lower_extension(input);
  if (ext == ".bpt" || ext == ".json") return surface_file_mesh(input, options);
  if (meshing::is_raster_path(input)) return heightfield_file_mesh(input);
  return meshing::read_mesh(input);  // refuses unknown extensions by name
}

meshing::Polyhedron surface_file_mesh(const std::filesystem::path& path,
                                      const meshing::TessellationOptions& options,
                                      meshing::EdgeList* iso_edges) {
  if (core::lower_extension(path) == ".bpt") {
    meshing::TessellationReport report;
    meshing::Polyhedron mesh =
        meshing::tessellate(meshing::read_bezier_patches(path), options, &report);
    if (iso_edges) *iso_edges = std::move(report.iso_edges);
    return mesh;
  }
  return tessellate_surfaces(read_surface_file(path), options, iso_edges);
}

meshing::Polyhedron heightfield_file_mesh(const std::filesystem::path& path,
                                          const meshing::HeightfieldMeshOptions& placement) {
  // A compressed image may hold a far larger grid than its size suggests:
  // its mesh is held to the budget of the fractal generators.
  const meshing::Raster heights = meshing::read_heightfield(path);
  const double samples = double(heights.width) * heights.height;
  core::check_memory(path.string() + ": the mesh of a " + std::to_string(heights.width) + "x" +
                         std::to_string(heights.height) + " heightfield",
                     meshing::mesh_bytes(samples, 2.0 * samples));
  return meshing::heightfield_mesh(heights, placement);
}

meshing::Polyhedron tessellate_surfaces(const std::vector<AnySurface>& surfaces,
                                        const meshing::TessellationOptions& options,
                                        meshing::EdgeList* iso_edges) {
  meshing::TessellationReport report;
  if (iso_edges) iso_edges->clear();
  std::vector<curves::BezierPatch> patches;
  meshing::Polyhedron mesh;
  mesh.request_vertex_normals();
  mesh.request_face_normals();
  for (const auto& s : surfaces) {
    if (const auto* patch = std::get_if<curves::BezierPatch>(&s))
      patches.push_back(*patch);
    else
      append(mesh, meshing::tessellate(std::get<curves::BSplineSurface>(s), options, &report),
             report.iso_edges, iso_edges);
  }
  if (!patches.empty())
    append(mesh, meshing::tessellate(patches, options, &report), report.iso_edges, iso_edges);
  mesh.update_face_normals();
  return mesh;
}

}  // namespace sightline::scene
