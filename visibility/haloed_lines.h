#pragma once

#include <span>
#include <vector>

#include "visibility/line_drawing.h"

namespace sightline::visibility {

// Haloed lines (Appel, Rohlf and Stein, "The haloed line effect for hidden
// line elimination", SIGGRAPH 1979): wherever one piece passes behind another
// in the image, the back piece is interrupted within `halo` pixels of the
// front one on each side (a gap of halo / sin(angle) along the back piece,
// at most 8 halo). Pieces that only meet at an end point are left alone.
std::vector<LinePiece> haloed_lines(std::span<const LinePiece> pieces, double halo);

}  // namespace sightline::visibility
