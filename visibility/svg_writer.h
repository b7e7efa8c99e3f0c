#pragma once

#include <string>

#include "visibility/figure.h"

namespace sightline::visibility {

// The figure as a standalone SVG 1.1 document whose user units are the
// figure's pixels (viewBox 0 0 width height). Paths become <polyline> or
// <polygon>, circles <circle>, labels <text> with a <tspan> subscript.
std::string to_svg(const Figure& figure);

// A coordinate as SVG text: three decimals, trailing zeros dropped ("12.5",
// "3", never "-0").
std::string svg_number(double value);

// Text made safe for SVG (XML) content and attribute values: & < > " escaped.
std::string svg_escaped(const std::string& text);

}  // namespace sightline::visibility
