#pragma once

#include <string>

#include "meshing/polyhedron.h"
#include "meshing/tessellate_surface.h"

namespace sightline::apps {

// The polyhedron of a command's INPUT: a mesh file (.obj .off .ply .stl), a
// Bezier patch file (.bpt) or a surface file (.json) tessellated with
// `options`, or the built-in teapot when `teapot` is set or INPUT is empty.
// Throws curves::InputError as the readers do.
meshing::Polyhedron load_mesh(const std::string& input, bool teapot,
                              const meshing::TessellationOptions& options);

// --grid UxV as tessellation options (empty: the defaults).
meshing::TessellationOptions grid_options(const std::string& grid);

}  // namespace sightline::apps
