#pragma once

#include <string>
#include <vector>

#include "apps/surface_file.h"
#include "meshing/polyhedron.h"
#include "meshing/tessellate_surface.h"

namespace sightline::apps {

// The polyhedron of a command's INPUT: a mesh file (.obj .off .ply .stl), a
// Bezier patch file (.bpt) or a surface file (.json) tessellated with
// `options`, a heightfield image (.png .exr .tif .tiff: a terrain mesh over
// [-1, 1]^2, see meshing/heightfield.h), or the built-in teapot when `teapot` is set or INPUT is
// empty. Throws curves::InputError as the readers do.
meshing::Polyhedron load_mesh(const std::string& input, bool teapot,
                              const meshing::TessellationOptions& options);

// The surfaces of a surface file tessellated into one polyhedron (Bezier
// patches together, welded at shared boundaries; each B-spline surface on its own).
meshing::Polyhedron tessellate_surfaces(const std::vector<AnySurface>& surfaces,
                                        const meshing::TessellationOptions& options);

// --grid UxV as tessellation options (empty: the defaults).
meshing::TessellationOptions grid_options(const std::string& grid);

}  // namespace sightline::apps
