#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "meshing/polyhedron.h"
#include "visibility/camera.h"
#include "visibility/line_drawing.h"
#include "visibility/projected_scene.h"
#include "visibility/world.h"

namespace sightline::visibility {

// The quantitative invisibility (QI) of a segment: the number of faces that
// hide each part of it, as runs over t in [0, 1].
struct QiRun {
  double t0 = 0.0, t1 = 1.0;
  int qi = 0;
};

// Appel's method for one segment of the scene's normalized space: the QI at
// one point, then propagated along the segment, changing by one wherever it
// passes behind a coverage edge of a face (a contour: silhouette, boundary or
// near-plane cut) and wherever it pierces a face. The faces the segment lies
// on are skipped. The QI comes from the segment handed over just before when
// this one `continues` it (carried across their shared vertex with the
// changes of the faces around it), and otherwise, or wherever that vertex is
// degenerate, from a ray test (counting the faces whose projection holds the
// point and which lie strictly nearer). A segment on a face that touches
// another component (an edge of a floor under a box standing on it) is
// counted triangle by triangle instead: there the faces on either side of an
// edge it crosses need not hide it alike. One object per thread.
class AppelScratch {
 public:
  void quantitative_invisibility(const ProjectedScene& scene, const ProjectedSegment& segment,
                                 std::vector<QiRun>& runs);
  // Ray tests made so far (the other segments carried their QI across a vertex).
  std::size_t ray_tests() const { return ray_tests_; }

 private:
  // Parameter distance from a shared vertex within which events belong to it.
  static constexpr double kVertexWindow = 1e-9;
  void trace_side(const ProjectedScene& scene, const ProjectedSegment& s, int side,
                  std::vector<QiRun>& runs);
  void trace_by_triangles(const ProjectedScene& scene, const ProjectedSegment& s,
                          std::vector<QiRun>& runs);
  // Runs from events_ (sorted) and the QI of the stretch before event `after`.
  void runs_from_events(std::size_t after, int qi, std::vector<QiRun>& runs);
  void new_round(const ProjectedScene& scene);  // fresh stamps for one segment
  bool collinear_ = false;
  std::vector<QiRun> other_;
  bool faces_around_hiding(const ProjectedScene& scene, int vertex, const glm::dvec3& at,
                           const glm::dvec3& toward, const ProjectedSegment& s, int& count);
  struct Carry {
    bool valid = false;
    int vertex = -1;
    int qi = 0;
    ProjectedSegment segment;
  };
  Carry carry_;
  std::size_t ray_tests_ = 0;
  struct Event {
    double t;
    int delta;
  };
  std::vector<std::uint32_t> triangle_stamp_, edge_stamp_;
  std::uint32_t round_ = 0;
  std::vector<Event> events_;
  std::vector<int> value_buffer_;
};

// A hidden-line drawing of the world by Appel's algorithm (Appel 1967): the
// selected edges (options.edges) and the polylines, each visible where its QI
// is zero, on their objects' layers. Works for any polyhedron: open or
// closed, non-convex, interpenetrating.
LineDrawing draw_appel(const World& world, const View& view, const HlrOptions& options = {});

// The same for a world of one mesh.
LineDrawing draw_appel(const meshing::Polyhedron& mesh, const View& view,
                       const HlrOptions& options = {});

// Any 3D segments (curves, iso-parameter lines, contour lines) drawn with
// their hidden parts removed by the faces of `scene`.
LineDrawing draw_appel(const ProjectedScene& scene, std::span<const WorldSegment> segments,
                       bool keep_hidden = false);

}  // namespace sightline::visibility
