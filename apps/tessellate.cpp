// sightline tessellate INPUT -o MESH: surfaces (a surface file, a Bezier patch
// file or the built-in teapot) into a mesh file, or a mesh file checked and
// converted to another format; statistics on stderr, polygon tables on stdout.
#include <iostream>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "apps/commands.h"
#include "apps/surface_file.h"
#include "curves/input_error.h"
#include "meshing/bezier_patch_file.h"
#include "meshing/mesh_file.h"
#include "meshing/mesh_stats.h"
#include "meshing/polygon_tables.h"
#include "meshing/teapot.h"
#include "meshing/tessellate_surface.h"

namespace sightline::apps {

namespace {

using curves::InputError;

struct TessellateCommand {
  std::string input;
  std::string output;
  bool teapot = false;
  std::string grid;
  double tolerance = 0.0;
  double angle = 15.0;
  bool triangles = false;
  bool tables = false;
};

std::string extension_of(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// Appends the mesh of `b` to `a`, its vertices renumbered.
void append(meshing::Polyhedron& a, const meshing::Polyhedron& b) {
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

meshing::Polyhedron run(const TessellateCommand& c) {
  meshing::TessellationOptions options;
  if (!c.grid.empty()) {
    const auto x = c.grid.find('x');
    try {
      if (x == std::string::npos) throw std::invalid_argument("no x");
      std::size_t used_u = 0, used_v = 0;
      options.grid_u = std::stoi(c.grid.substr(0, x), &used_u);
      options.grid_v = std::stoi(c.grid.substr(x + 1), &used_v);
      if (used_u != x || used_v != c.grid.size() - x - 1) throw std::invalid_argument("trailing");
    } catch (const std::exception&) {
      throw InputError("--grid " + c.grid + ": expected UxV, two whole numbers such as 16x16");
    }
    if (options.grid_u < 1 || options.grid_v < 1 || options.grid_u > 1024 ||
        options.grid_v > 1024) {
      throw InputError("--grid " + c.grid + ": each count must be between 1 and 1024");
    }
  }
  options.tolerance = c.tolerance;
  options.max_angle = c.angle;
  options.triangles = c.triangles;
  meshing::TessellationReport report;
  if (c.teapot || c.input.empty()) {
    const auto patches = meshing::teapot();
    return meshing::tessellate(patches, options, &report);
  }
  const std::string ext = extension_of(c.input);
  if (ext == ".bpt") {
    const auto patches = meshing::read_bezier_patches(c.input);
    return meshing::tessellate(patches, options, &report);
  }
  if (ext == ".json") {
    const auto surfaces = read_surface_file(c.input);
    std::vector<curves::BezierPatch> patches;
    meshing::Polyhedron mesh;
    mesh.request_vertex_normals();
    mesh.request_face_normals();
    for (const auto& s : surfaces) {
      if (const auto* patch = std::get_if<curves::BezierPatch>(&s))
        patches.push_back(*patch);
      else
        append(mesh, meshing::tessellate(std::get<curves::BSplineSurface>(s), options, &report));
    }
    if (!patches.empty()) append(mesh, meshing::tessellate(patches, options, &report));
    mesh.update_face_normals();
    return mesh;
  }
  return meshing::read_mesh(c.input);  // refuses unknown extensions by name
}

}  // namespace

void register_tessellate(CLI::App& app) {
  auto c = std::make_shared<TessellateCommand>();
  auto* cmd = app.add_subcommand(
      "tessellate",
      "Tessellate surfaces (surface file .json, Bezier patches .bpt, --teapot) into a mesh file, "
      "or convert a mesh file (.obj .off .ply .stl)");
  cmd->add_option("INPUT", c->input, "Surface file, Bezier patch file or mesh file");
  cmd->add_option("-o,--output", c->output, "Output mesh: .obj, .off, .ply or .stl")->required();
  cmd->add_flag("--teapot", c->teapot, "Tessellate the built-in Utah teapot (the default)");
  auto* grid = cmd->add_option("--grid", c->grid, "UxV cells per patch (uniform; default 8x8)");
  auto* tol = cmd->add_option("--tol", c->tolerance, "Chordal tolerance in model units (adaptive)")
                  ->check(CLI::PositiveNumber);
  grid->excludes(tol);
  cmd->add_option("--angle", c->angle,
                  "With --tol: largest angle between neighbouring normals, degrees")
      ->check(CLI::Range(1.0, 90.0));
  cmd->add_flag("--triangles", c->triangles, "Split quads into triangles");
  cmd->add_flag("--tables", c->tables,
                "Print the vertex, edge and polygon-surface tables and plane equations on stdout");
  cmd->callback([c] {
    if (c->teapot && !c->input.empty()) throw InputError("give either INPUT or --teapot, not both");
    meshing::mesh_format(c->output);  // an unknown output format fails before any work
    const meshing::Polyhedron mesh = run(*c);
    if (mesh.n_faces() == 0) {
      const std::string what = c->input.empty() ? std::string("the teapot") : c->input;
      throw InputError(what + ": the tessellation has no faces (every patch is degenerate)");
    }
    meshing::write_mesh(mesh, c->output);
    std::cerr << "sightline: " << meshing::format_stats(meshing::mesh_stats(mesh)) << "\n";
    if (c->tables) std::cout << meshing::format_tables(meshing::polygon_tables(mesh));
  });
}

}  // namespace sightline::apps
