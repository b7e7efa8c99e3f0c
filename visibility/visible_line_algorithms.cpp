#include "visibility/visible_line_algorithms.h"

#include <array>

#include "visibility/appel.h"
#include "visibility/roberts.h"

namespace sightline::visibility {

namespace {

// The table holds plain function pointers; the overloads need a choice.
LineDrawing appel(const World& w, const View& v, const HlrOptions& o) {
  return draw_appel(w, v, o);
}
LineDrawing roberts(const World& w, const View& v, const HlrOptions& o) {
  return draw_roberts(w, v, o);
}

}  // namespace

std::span<const VisibleLineAlgorithm> visible_line_algorithms() {
  static constexpr std::array<VisibleLineAlgorithm, 2> algorithms = {{
      {"appel", "quantitative invisibility, any polyhedron (Appel 1967)", appel},
      {"roberts", "convex solids, each edge against each solid (Roberts 1963)", roberts},
  }};
  return algorithms;
}

std::optional<VisibleLineAlgorithm> find_visible_line_algorithm(std::string_view name) {
  for (const auto& a : visible_line_algorithms())
    if (a.name == name) return a;
  return std::nullopt;
}

}  // namespace sightline::visibility
