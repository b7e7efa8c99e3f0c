#pragma once

#include <optional>
#include <span>
#include <string_view>

#include "visibility/a_buffer.h"
#include "visibility/projected_scene.h"
#include "visibility/visibility_buffer.h"

namespace sightline::visibility {

// A hidden-surface solver: which triangle of the projected scene is seen at
// each pixel centre. Every solver answers with the shared fill rule of
// scan_convert.h, so that all of them give the same buffer up to ties (two
// faces meeting within rounding of a pixel centre).
// Where a solver decides visibility, as Hearn and Baker classify the methods:
// comparing objects and their parts (object space), pixel by pixel (image
// space), or both (the depth sort orders objects, then settles pixels).
enum class SolverSpace { object, image, both };

// "object space", "image space" or "object and image space".
std::string_view space_name(SolverSpace space);

struct HiddenSurfaceSolver {
  std::string_view name;     // as `render --solver` spells it
  std::string_view summary;  // one line for --help
  VisibilityBuffer (*solve)(const ProjectedScene&, SolverStats&);
  SolverSpace space;
  // A solver that antialiases by itself (the A-buffer): its fragments with
  // S x S subsamples a pixel from the scene projected at S times the size, and
  // S when none is asked for. The others antialias by supersampling.
  FragmentBuffer (*fragments)(const ProjectedScene& fine, int samples, SolverStats&) = nullptr;
  int default_antialias = 1;
};

// Every solver, the z-buffer first (the reference of the tests).
std::span<const HiddenSurfaceSolver> hidden_surface_solvers();

// The solver of that name, or nothing.
std::optional<HiddenSurfaceSolver> find_solver(std::string_view name);

}  // namespace sightline::visibility
