#pragma once

#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "visibility/line_drawing.h"

namespace sightline::visibility {

// A chain of pieces of one kind, ready for a pen.
struct Polyline {
  std::vector<glm::dvec2> points;
  EdgeKind kind = EdgeKind::smooth;
  int layer = -1;  // as LinePiece::layer
};

struct ChainOptions {
  double min_length = 0.05;     // pixels; shorter pieces (after merging) are dropped
  double join_distance = 1e-6;  // pixels; end points closer than this are one point
  bool order_for_pen = true;    // reorder (and reverse) polylines to shorten pen-up travel
};

// What chaining did: the pen-up travel (pixels) from the origin through the
// pieces in the order they came (each drawn from a to b), and through the
// polylines in the order chosen.
struct ChainReport {
  std::size_t pieces_in = 0, pieces_merged = 0, pieces_dropped = 0, polylines = 0;
  double travel_before = 0.0, travel_after = 0.0;
};

// Plotter-ready paths from visible (or hidden) pieces: pieces that overlap on
// one line are merged so that every stroke is drawn once, pieces shorter than
// the minimum are dropped, pieces that meet end to end are chained into long
// polylines (of one kind each), and the polylines are ordered greedily by
// nearest end point, reversing them where that helps, to keep the pen's travel
// short.
std::vector<Polyline> chain_polylines(std::span<const LinePiece> pieces,
                                      const ChainOptions& options = {},
                                      ChainReport* report = nullptr);

}  // namespace sightline::visibility
