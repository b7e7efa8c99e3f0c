#pragma once

#include <cstddef>
#include <string>

#include "fractals/fractal_tree.h"
#include "meshing/polyhedron.h"

namespace sightline::fractals {

// The self-similar generators' meshes, each refused before any work when it
// would take more than the memory budget: core::check_memory throws
// core::InputError naming `what` (such as "fractal tree --depth 12") and
// the bytes it would take. Otherwise they throw as the generators do.

// The Sierpinski gasket as a flat mesh of 3^depth triangles.
meshing::Polyhedron budgeted_gasket(int depth, const std::string& what);
// The Sierpinski tetrahedron: 4^depth closed tetrahedra.
meshing::Polyhedron budgeted_tetrahedron(int depth, const std::string& what);
// The Koch snowflake as one flat face of 3 * 4^depth sides in the plane z = 0.
meshing::Polyhedron budgeted_snowflake(int depth, const std::string& what);
// The fractal tree.
meshing::Polyhedron budgeted_tree(const TreeOptions& options, const std::string& what);

// Bytes the other generators take, for core::check_memory before the work:
// the figures of the gasket and the Koch curves (2D drawings, not meshes);
// clouds and escape-time images of w x h pixels; point sets (the chaos game,
// inverse iteration) of n points; the deterministic IFS of `maps` maps to
// `depth` levels.
double gasket_figure_bytes(int depth);
double koch_bytes(int depth);
double clouds_bytes(int width, int height);
double escape_time_bytes(int width, int height);
double point_set_bytes(double points);
double ifs_deterministic_bytes(std::size_t maps, int depth);

}  // namespace sightline::fractals
