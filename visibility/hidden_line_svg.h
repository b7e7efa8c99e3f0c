#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "visibility/chain_polylines.h"
#include "visibility/figure.h"

namespace sightline::visibility {

struct HiddenLineSvgOptions {
  // Stroke width: pixels, or millimetres on a page.
  double stroke_width = 1.0;
  // With a page (width, height in millimetres) the SVG is in millimetres and
  // the image rectangle is fitted and centred inside the margin; without one
  // width, height and viewBox are the image size in pixels.
  std::optional<glm::dvec2> page_mm;
  double margin_mm = 10.0;
  std::vector<double> hidden_dash{4.0, 3.0};  // in the units of the stroke width
};

// A named page size: "a4", "a3", "a5", "letter", "legal" (portrait, any case)
// or "WxH" in millimetres such as "300x200". Empty when the name is unknown.
std::optional<glm::dvec2> page_size_mm(const std::string& name);

// A hidden-line drawing as plotter-ready SVG, one Inkscape layer per pen.
// Polylines without a layer of their own (layer -1): the visible ones in the
// group id="visible", one layer per edge kind inside it
// (id="visible-silhouette", label "silhouette", and so on); the hidden ones,
// when given, in the layer id="hidden" class="hidden", dashed. Polylines on
// layer i: the layer id="layer-NAME" labelled `layers[i]` (NAME is the label
// with every character but letters, digits, '-' and '_' turned into '_'),
// holding the visible ones and, in the sublayer id="layer-NAME-hidden"
// class="hidden", the hidden ones, dashed. Strokes are attributes on the
// groups.
std::string hidden_line_svg(int width, int height, std::span<const Polyline> visible,
                            std::span<const Polyline> hidden,
                            const HiddenLineSvgOptions& options = {},
                            std::span<const std::string> layers = {});

// The same drawing as a figure (for PNG output and the gallery): black visible
// lines over white, hidden lines grey and dashed.
Figure hidden_line_figure(int width, int height, std::span<const Polyline> visible,
                          std::span<const Polyline> hidden, double stroke_width = 1.0);

}  // namespace sightline::visibility
