#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "meshing/heightfield.h"
#include "meshing/polyhedron.h"
#include "meshing/tessellate_surface.h"
#include "scene/surface_file.h"

namespace sightline::scene {

// The polyhedron of a command's INPUT: a mesh file (.obj .off .ply .stl), a
// Bezier patch file (.bpt) or a surface file (.json) tessellated with
// `options`, a heightfield image (.png .exr .tif .tiff: a terrain mesh over
// [-1, 1]^2, see meshing/heightfield.h), or the built-in teapot when `teapot` is set or INPUT is
// empty. Throws core::InputError as the readers do.
meshing::Polyhedron load_mesh(const std::string& input, bool teapot,
                              const meshing::TessellationOptions& options);

// A surface file (.json) or Bezier patch file (.bpt) tessellated; with
// iso-parameter lines in the options, `iso_edges` (when given) gets their
// edges (meshing::TessellationReport::iso_edges).
meshing::Polyhedron surface_file_mesh(const std::filesystem::path& path,
                                      const meshing::TessellationOptions& options,
                                      meshing::EdgeList* iso_edges = nullptr);

// The terrain mesh of an elevation image (meshing::read_heightfield), refused
// before it is built when it would exceed the memory budget.
meshing::Polyhedron heightfield_file_mesh(const std::filesystem::path& path,
                                          const meshing::HeightfieldMeshOptions& placement = {});

// The surfaces of a surface file tessellated into one polyhedron (Bezier
// patches together, welded at shared boundaries; each B-spline surface on its
// own), and the edges of their iso-parameter lines in `iso_edges` (when given).
meshing::Polyhedron tessellate_surfaces(const std::vector<AnySurface>& surfaces,
                                        const meshing::TessellationOptions& options,
                                        meshing::EdgeList* iso_edges = nullptr);

}  // namespace sightline::scene
