#pragma once

#include <optional>
#include <span>
#include <string_view>

#include "visibility/camera.h"
#include "visibility/line_drawing.h"
#include "visibility/world.h"

namespace sightline::visibility {

// A visible-line algorithm: the hidden-line drawing of a world. Both follow
// the one rule of visibility of DESIGN.md, so that they agree where both
// apply (Roberts' algorithm only to convex solids).
struct VisibleLineAlgorithm {
  std::string_view name;     // as `hlr --algorithm` spells it
  std::string_view summary;  // one line for --help
  LineDrawing (*draw)(const World&, const View&, const HlrOptions&);
};

// Every visible-line algorithm, Appel's first (it takes any polyhedron).
std::span<const VisibleLineAlgorithm> visible_line_algorithms();

// The algorithm of that name, or nothing.
std::optional<VisibleLineAlgorithm> find_visible_line_algorithm(std::string_view name);

}  // namespace sightline::visibility
