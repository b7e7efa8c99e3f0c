#pragma once

#include <optional>
#include <span>
#include <string_view>

#include "visibility/projected_scene.h"
#include "visibility/visibility_buffer.h"

namespace sightline::visibility {

// A hidden-surface solver: which triangle of the projected scene is seen at
// each pixel centre. Every solver answers with the shared fill rule of
// scan_convert.h, so that all of them give the same buffer up to ties (two
// faces meeting within rounding of a pixel centre).
struct HiddenSurfaceSolver {
  std::string_view name;     // as `render --solver` spells it
  std::string_view summary;  // one line for --help
  VisibilityBuffer (*solve)(const ProjectedScene&, SolverStats&);
};

// Every solver, the z-buffer first (the reference of the tests).
std::span<const HiddenSurfaceSolver> hidden_surface_solvers();

// The solver of that name, or nothing.
std::optional<HiddenSurfaceSolver> find_solver(std::string_view name);

}  // namespace sightline::visibility
