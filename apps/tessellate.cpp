// sightline tessellate INPUT -o MESH: surfaces (a surface file, a Bezier patch
// file or the built-in teapot) into a mesh file, or a mesh file checked and
// converted to another format; statistics on stderr, polygon tables on stdout.
#include <iostream>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "apps/commands.h"
#include "apps/help.h"
#include "apps/option_values.h"
#include "core/input_error.h"
#include "meshing/bezier_patch_file.h"
#include "meshing/mesh_file.h"
#include "meshing/mesh_stats.h"
#include "meshing/polygon_tables.h"
#include "meshing/teapot.h"
#include "meshing/tessellate_surface.h"
#include "scene/load_mesh.h"

namespace sightline::apps {

namespace {

using core::InputError;

struct TessellateCommand {
  std::string input;
  std::string output;
  bool teapot = false;
  std::string grid;
  double tolerance = 0.0;
  double angle = 15.0;
  bool triangles = false;
  bool ascii = false;
  bool tables = false;
};

}  // namespace

void register_tessellate(CLI::App& app) {
  auto c = std::make_shared<TessellateCommand>();
  auto* cmd = app.add_subcommand(
      "tessellate",
      "Tessellate surfaces (surface file .json, Bezier patches .bpt, --teapot) into a mesh file, "
      "or convert a mesh file (.obj .off .ply .stl)");
  cmd->add_option("INPUT", c->input, "Surface file, Bezier patch file or mesh file");
  set_examples(cmd, {"sightline tessellate --teapot --grid 8x8 -o teapot.obj",
                     "sightline tessellate out/teapot.bpt --tol 0.01 --triangles -o teapot.ply",
                     "sightline tessellate teapot.ply -o teapot.stl"});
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
  cmd->add_flag("--ascii", c->ascii, "Write PLY as text (default: binary little-endian)");
  cmd->add_flag("--tables", c->tables,
                "Print the vertex, edge and polygon-surface tables and plane equations on stdout");
  cmd->callback([c] {
    if (c->teapot && !c->input.empty())
      throw core::InputError("give either INPUT or --teapot, not both");
    meshing::mesh_format(c->output);  // an unknown output format fails before any work
    meshing::TessellationOptions options = grid_options(c->grid);
    options.tolerance = c->tolerance;
    options.max_angle = c->angle;
    options.triangles = c->triangles;
    const meshing::Polyhedron mesh = scene::load_mesh(c->input, c->teapot, options);
    if (mesh.n_faces() == 0) {
      const std::string what = c->input.empty() ? std::string("the teapot") : c->input;
      throw core::InputError(what + ": the tessellation has no faces (every patch is degenerate)");
    }
    meshing::MeshWriteOptions write;
    write.encoding = c->ascii ? meshing::MeshEncoding::ascii : meshing::MeshEncoding::binary;
    meshing::write_mesh(mesh, c->output, write);
    std::cerr << "sightline: " << meshing::format_stats(meshing::mesh_stats(mesh)) << "\n";
    if (c->tables) std::cout << meshing::format_tables(meshing::polygon_tables(mesh));
  });
}

}  // namespace sightline::apps
