#pragma once

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "visibility/edge_selection.h"
#include "visibility/hatching.h"
#include "visibility/projected_scene.h"

namespace sightline::visibility {

// A straight piece of a drawn line in image coordinates (pixels).
struct LinePiece {
  glm::dvec2 a, b;
  EdgeKind kind = EdgeKind::smooth;
  double depth_a = 0.0, depth_b = 0.0;  // normalized depth at the ends (see View)
  int layer = -1;                       // index into LineDrawing::layers; -1: by edge kind
};

// What a hidden-line run did, for the summary.
struct HlrStats {
  std::size_t edges_considered = 0;  // selected edges (or polyline segments)
  std::size_t occluders = 0;         // triangles that can hide
  std::size_t culled_faces = 0;      // back faces left out safely
  double visible_length = 0.0;       // pixels
  double hidden_length = 0.0;        // pixels
  double milliseconds = 0.0;         // visibility alone
};

// The result of a visible-line algorithm: the visible pieces, and the hidden
// ones when they were asked for, in image coordinates of the view's image.
struct LineDrawing {
  int width = 0, height = 0;
  std::vector<LinePiece> visible;
  std::vector<LinePiece> hidden;
  // The names of the layers (pens) the pieces are drawn on; pieces without
  // one are drawn on layers by their edge kind.
  std::vector<std::string> layers;
  HlrStats stats;
};

struct HlrOptions {
  EdgeSelectionOptions edges;
  SceneOptions scene;
  bool keep_hidden = false;           // also collect the hidden pieces
  std::optional<HatchOptions> hatch;  // tone drawn with lines (hatching.h)
};

// One line to test: a segment in the perspective-normalized space of the view
// (image px, py and depth, see ProjectedTriangle), with the faces it lies on,
// which never hide it (-1 for none).
struct ProjectedSegment {
  glm::dvec3 a, b;
  int face0 = -1, face1 = -1;
  int vertex_a = -1, vertex_b = -1;  // mesh vertices at the ends (-1: none, or cut)
  // The segment before it, handed to the same visibility object just before,
  // ended at a, uncut: state may be carried across the vertex.
  bool continues = false;
};

// A part [t0, t1] of a segment, t in [0, 1], hidden or not.
struct VisibilityRun {
  double t0 = 0.0, t1 = 1.0;
  bool hidden = false;
};

// The visibility of one segment, as each algorithm provides it: fills the
// runs, which cover [0, 1] in order. One per thread, holding its scratch.
using SegmentVisibility = std::function<void(const ProjectedSegment&, std::vector<VisibilityRun>&)>;

// The shared pipeline of the visible-line algorithms: each segment is clipped
// at the near plane, projected, handed to a SegmentVisibility (in parallel,
// one from `make_visibility()` per thread, over fixed chunks of consecutive
// segments handed over in order) and its runs turned into image pieces. A
// segment is marked `continues` when the list says so, the segment before it
// is in the same chunk and both were whole at their shared end. The output
// does not depend on the number of threads.
LineDrawing trace_segments(const View& view, std::span<const WorldSegment> segments,
                           bool keep_hidden,
                           const std::function<SegmentVisibility()>& make_visibility);

// The world segments of a 3D polyline (such as a curve, an iso-parameter line
// or a contour line) drawn with the kind `kind`.
void append_polyline_segments(std::span<const glm::dvec3> polyline, EdgeKind kind,
                              std::vector<WorldSegment>& out);

}  // namespace sightline::visibility
