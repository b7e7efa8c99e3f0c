#include "visibility/solvers.h"

#include <array>

#include "visibility/a_buffer.h"
#include "visibility/bsp_tree.h"
#include "visibility/depth_sort.h"
#include "visibility/ray_casting.h"
#include "visibility/warnock.h"
#include "visibility/watkins_scanline.h"
#include "visibility/weiler_atherton.h"
#include "visibility/z_buffer.h"

namespace sightline::visibility {

std::span<const HiddenSurfaceSolver> hidden_surface_solvers() {
  static constexpr std::array<HiddenSurfaceSolver, 8> solvers = {{
      {"zbuffer", "depth buffer (Catmull 1974)", solve_z_buffer, SolverSpace::image},
      {"abuffer",
       "Carpenter's A-buffer (1984): fragments with coverage masks of S x S subsamples, resolved "
       "front to back (antialiased, 4 x 4 unless --antialias says)",
       solve_a_buffer, SolverSpace::image, solve_a_buffer_fragments, 4},
      {"depth-sort", "Newell, Newell and Sancha: sorted by depth, tested, split, painted",
       solve_depth_sort, SolverSpace::both},
      {"bsp", "a binary space-partitioning tree, built once, drawn back to front (Fuchs 1980)",
       solve_bsp_tree, SolverSpace::object},
      {"scanline", "Watkins' scan lines: edge tables, in/out flags, spans cut where planes cross",
       solve_watkins_scanline, SolverSpace::image},
      {"warnock", "Warnock's area subdivision down to single pixels", solve_warnock,
       SolverSpace::image},
      {"weiler-atherton", "clipping by the front-most polygon into inside and outside lists",
       solve_weiler_atherton, SolverSpace::object},
      {"raycast", "a ray per pixel centre through a bounding volume hierarchy (Appel 1968)",
       solve_ray_casting, SolverSpace::image},
  }};
  return solvers;
}

std::string_view space_name(SolverSpace space) {
  switch (space) {
    case SolverSpace::object:
      return "object space";
    case SolverSpace::image:
      return "image space";
    case SolverSpace::both:
      return "object and image space";
  }
  return "";
}

std::optional<HiddenSurfaceSolver> find_solver(std::string_view name) {
  for (const auto& s : hidden_surface_solvers())
    if (s.name == name) return s;
  return std::nullopt;
}

}  // namespace sightline::visibility
