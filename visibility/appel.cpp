// Appel's algorithm: quantitative invisibility.
//
// A. Appel, "The notion of quantitative invisibility and the machine rendering
// of solids", Proc. ACM National Conference, 1967.
//
// The quantitative invisibility (QI) of a point is the number of faces that
// hide it. It changes along a line only where the line passes behind the edge
// of the region a face covers in the image (Appel's contour lines) or where the
// line passes through a face. So, for each segment:
//  1. Find the contour lines near the segment in the scene's grid of coverage
//     edges (silhouettes, boundaries, cuts at the near plane), and the
//     interpenetrating faces near it (only those can be pierced by a mesh
//     edge; any other line is tested against every face). Faces wholly beyond
//     the segment, or wholly in front of its line, cannot change its QI.
//  2. Collect the events: the segment crosses a coverage edge while behind
//     that face's plane (+1 entering the face's projection, -1 leaving it), or
//     pierces a face inside its projection (+1 going behind it, -1 coming out).
//     The faces the segment lies on are left out, so the edges toward them
//     count as coverage edges too. The side tests are exact (orient2d) with a
//     half-open rule at vertices, so that a line through a shared vertex
//     counts one crossing.
//  3. The QI at one point: carried over from the edge before, when this edge
//     continues a chain, with the change that the faces around their shared
//     vertex make (Appel's propagation from vertex to vertex); otherwise, and
//     wherever that vertex is degenerate, by a ray test in the longest stretch
//     without events, counting the faces whose projection holds the point and
//     that lie strictly nearer (a point on a face's outline decided by the
//     same half-open rule as the crossings).
//  4. Propagate the QI from that point forward and backward through the events.
// The segment is visible where its QI is zero. A segment that runs along a
// face's outline is traced with its line moved to each side and is hidden
// where either trace hides it: the closed projection holds it either way.
#include "visibility/appel.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>

#include "visibility/predicates.h"

namespace sightline::visibility {

namespace {

glm::dvec2 xy(const glm::dvec3& p) {
  return {p.x, p.y};
}

double cross(const glm::dvec2& u, const glm::dvec2& v) {
  return u.x * v.y - u.y * v.x;
}

// Whether q lies in the triangle's projection under the same rule as the
// crossing tests: those count a vertex on the segment's line as lying right of
// it, as if the line were moved an infinitesimal step to its left. So a point
// on an edge of the triangle is inside when that step (along `left`) enters
// the triangle, and a point on two edges (a vertex) when it enters both.
bool covers_left_of(const ProjectedTriangle& t, const glm::dvec2& q, const glm::dvec2& left,
                    const glm::dvec2& along) {
  for (int e = 0; e < 3; ++e) {
    const glm::dvec2 p0 = xy(t.p[e]), p1 = xy(t.p[(e + 1) % 3]);
    const int o = orient2d(p0, p1, q);
    if (o > 0) continue;
    if (o < 0) return false;
    const double c = cross(p1 - p0, left);
    if (c < 0.0 || (c == 0.0 && cross(p1 - p0, along) <= 0.0)) return false;
  }
  return true;
}

// Where the line through a and b crosses the line through p and q, as a
// parameter of a -> b clamped to [0, 1] (0.5 when they are parallel); the
// same bits for both directions of an edge, so neighbours sharing it agree.
double crossing_parameter(const glm::dvec2& a, const glm::dvec2& b, glm::dvec2 p, glm::dvec2 q) {
  if (q.x < p.x || (q.x == p.x && q.y < p.y)) std::swap(p, q);
  const double denominator = cross(b - a, q - p);
  return std::clamp(denominator != 0.0 ? cross(p - a, q - p) / denominator : 0.5, 0.0, 1.0);
}

bool has_corner(const ProjectedTriangle& t, int vertex) {
  return t.vertex[0] == vertex || t.vertex[1] == vertex || t.vertex[2] == vertex;
}

}  // namespace

bool AppelScratch::faces_around_hiding(const ProjectedScene& scene, int v, const glm::dvec3& at,
                                       const glm::dvec3& toward, const ProjectedSegment& s,
                                       int& count) {
  // The segment leaves the vertex `at` toward `toward`; count the triangles of
  // the faces around the vertex (other than the segment's own) that hide it
  // there: for a triangle with the vertex as a corner, the direction lies
  // strictly inside its corner and the segment goes behind its plane; for
  // another triangle of such a face, as at the vertex itself. A direction
  // along a triangle's edge, or a vertex on a triangle's outline or plane,
  // leaves the count undecided (false).
  if (v < 0) return false;
  count = 0;
  const glm::dvec2 w(toward), x(at);
  const double tol_w = ProjectedScene::depth_tolerance(toward.z);
  const double tol_x = ProjectedScene::depth_tolerance(at.z);
  for (std::uint32_t k = scene.vertex_start[v]; k < scene.vertex_start[v + 1]; ++k) {
    const int f = scene.faces_around[k];
    if (f == s.face0 || f == s.face1) continue;
    for (std::uint32_t i = scene.face_triangles[f]; i < scene.face_triangles[f + 1]; ++i) {
      const ProjectedTriangle& t = scene.triangles[i];
      int c = 0;
      while (c < 3 && t.vertex[c] != v) ++c;
      if (c < 3) {
        const glm::dvec2 pv = xy(t.p[c]), pp = xy(t.p[(c + 1) % 3]), pq = xy(t.p[(c + 2) % 3]);
        const int o1 = orient2d(pv, pp, w), o2 = orient2d(pv, w, pq);
        if (o1 == 0 || o2 == 0) return false;
        if (o1 > 0 && o2 > 0 && toward.z - t.depth_at(w) > tol_w) ++count;
        continue;
      }
      int inside = 0, on = 0;
      for (int e = 0; e < 3; ++e) {
        const int o = orient2d(xy(t.p[e]), xy(t.p[(e + 1) % 3]), x);
        inside += o > 0;
        on += o == 0;
      }
      if (inside + on < 3) continue;  // outside
      const double gap = at.z - t.depth_at(x);
      if (on > 0 || std::abs(gap) <= tol_x) return false;
      if (gap > tol_x) ++count;
    }
  }
  return true;
}

void AppelScratch::quantitative_invisibility(const ProjectedScene& scene, const ProjectedSegment& s,
                                             std::vector<QiRun>& runs) {
  const auto touching = [&](int face) { return face >= 0 && scene.touching[face]; };
  if (touching(s.face0) || touching(s.face1)) {
    trace_by_triangles(scene, s, runs);
    carry_.valid = false;  // the next edge makes its own ray test
    return;
  }
  // A segment that runs along the outline of a face's projection lies in its
  // closed projection; the half-open rule sees it on one side of the line
  // only, so such a segment is traced with the line moved to either side and
  // is hidden wherever either sees it hidden.
  trace_side(scene, s, 1, runs);
  if (!collinear_) return;
  const Carry carry = carry_;
  trace_side(scene, s, -1, other_);
  carry_ = carry;
  carry_.valid = false;
  std::vector<QiRun> merged;
  std::size_t i = 0, j = 0;
  double t = 0.0;
  while (i < runs.size() && j < other_.size()) {
    const double end = std::min(runs[i].t1, other_[j].t1);
    const int qi = std::max(runs[i].qi, other_[j].qi);
    if (!merged.empty() && merged.back().qi == qi)
      merged.back().t1 = end;
    else
      merged.push_back({t, end, qi});
    t = end;
    if (runs[i].t1 <= end) ++i;
    if (other_[j].t1 <= end) ++j;
  }
  if (!merged.empty()) merged.back().t1 = 1.0;
  runs.swap(merged);
}

void AppelScratch::trace_side(const ProjectedScene& scene, const ProjectedSegment& s, int side,
                              std::vector<QiRun>& runs) {
  runs.clear();
  collinear_ = false;
  const auto& triangles = scene.triangles;
  new_round(scene);
  const glm::dvec2 a = xy(s.a), b = xy(s.b);
  const double tol_a = ProjectedScene::depth_tolerance(s.a.z);
  const double tol_b = ProjectedScene::depth_tolerance(s.b.z);
  auto own = [&](int face) { return face == s.face0 || face == s.face1; };
  auto depth_gap = [&](const ProjectedTriangle& t, double& da, double& db) {
    da = s.a.z - t.depth_at(a);
    db = s.b.z - t.depth_at(b);
    return da > tol_a || db > tol_b;  // behind the face's plane somewhere
  };
  events_.clear();

  // 2a. Crossings of coverage edges (p -> q with the triangle's inside on the
  // left), counted where the segment lies behind the triangle's plane.
  // A coverage edge through an end of the segment, of a triangle that does
  // not have that end's vertex as a corner, leaves the QI at that vertex
  // undecided for the propagation between edges (it then falls back on a
  // ray test).
  bool undecided_a = false, undecided_b = false;
  auto within = [](const glm::dvec2& p, const glm::dvec2& q, const glm::dvec2& x) {
    return x.x >= std::min(p.x, q.x) && x.x <= std::max(p.x, q.x) && x.y >= std::min(p.y, q.y) &&
           x.y <= std::max(p.y, q.y);
  };
  auto crossing = [&](const ProjectedTriangle& t, const glm::dvec2& p, const glm::dvec2& q,
                      double da, double db) {
    const int oa = orient2d(p, q, a), ob = orient2d(p, q, b);
    if (oa == 0 && s.vertex_a >= 0 && within(p, q, a) && !has_corner(t, s.vertex_a))
      undecided_a = true;
    if (ob == 0 && s.vertex_b >= 0 && within(p, q, b) && !has_corner(t, s.vertex_b))
      undecided_b = true;
    if (oa == 0 && ob == 0) {  // along the segment's line
      if (std::max(glm::dot(p - a, b - a), glm::dot(q - a, b - a)) > 0.0 &&
          std::min(glm::dot(p - a, b - a), glm::dot(q - a, b - a)) < glm::dot(b - a, b - a))
        collinear_ = true;
      return;
    }
    const bool left_b = ob > 0;
    if ((oa > 0) == left_b) return;
    // A vertex on the segment's line counts as lying to the side the line is
    // moved away from (right for side 1, left for side -1).
    if ((side * orient2d(a, b, p) > 0) == (side * orient2d(a, b, q) > 0)) return;
    const double tc = crossing_parameter(a, b, p, q);
    const double d = da + tc * (db - da);
    const double tol = ProjectedScene::depth_tolerance(s.a.z + tc * (s.b.z - s.a.z));
    if (d < -tol) return;  // in front of the plane where it crosses
    // On the plane where it crosses (it touches the triangle's outline in
    // space, as an edge running under an object standing on it): counted when
    // it is behind the plane on the crossing's inside side, toward b when
    // entering, toward a when leaving.
    if (d <= tol && !(left_b ? db > tol_b : da > tol_a)) return;
    events_.push_back({tc, left_b ? 1 : -1});
  };
  // Faces wholly beyond the segment's far end cannot hide any of it.
  const double far = std::max(s.a.z, s.b.z);
  scene.coverage_grid.for_each_near_segment_below(a, b, far, [&](std::uint32_t i) {
    if (edge_stamp_[i] == round_) return;
    edge_stamp_[i] = round_;
    const CoverageEdge e = scene.coverage_edges[i];
    const ProjectedTriangle& t = triangles[e.triangle()];
    double da, db;
    if (own(t.face) || !depth_gap(t, da, db)) return;
    crossing(t, xy(t.p[e.edge()]), xy(t.p[(e.edge() + 1) % 3]), da, db);
  });
  // The segment's own faces are left out, so the edges of the triangles
  // across their outlines bound the coverage for it as well.
  for (const int f : {s.face0, s.face1}) {
    if (f < 0 || (f == s.face1 && s.face1 == s.face0)) continue;
    for (std::uint32_t k = scene.face_start[f]; k < scene.face_start[f + 1]; ++k) {
      const std::int32_t code = scene.across[k];
      if (code < 0) continue;
      const ProjectedTriangle& t = triangles[code / 4];
      const int e = static_cast<int>(code % 4);
      double da, db;
      if (own(t.face) || (t.coverage_edges & (1u << e)) || !depth_gap(t, da, db)) continue;
      crossing(t, xy(t.p[e]), xy(t.p[(e + 1) % 3]), da, db);
    }
  }

  // 2b. Piercings: a mesh edge can only pass through a triangle that
  // interpenetrates another; any other line is tested against all.
  auto piercing = [&](std::uint32_t k) {
    if (triangle_stamp_[k] == round_) return;
    triangle_stamp_[k] = round_;
    const ProjectedTriangle& t = triangles[k];
    double da, db;
    if (own(t.face) || !depth_gap(t, da, db)) return;
    // An end on the face's plane inside it: the segment touches the face there.
    if (s.vertex_a >= 0 && std::abs(da) <= tol_a && !has_corner(t, s.vertex_a) && covers(t, a))
      undecided_a = true;
    if (s.vertex_b >= 0 && std::abs(db) <= tol_b && !has_corner(t, s.vertex_b) && covers(t, b))
      undecided_b = true;
    if ((da > tol_a) == (db > tol_b) || !(da > tol_a ? db < -tol_b : da < -tol_a)) return;
    // Where the segment passes through the plane on one of the triangle's
    // coverage edges, the crossing of that edge counts the change (see 2a).
    for (int e = 0; e < 3; ++e) {
      if (!(t.coverage_edges & (1u << e))) continue;
      const glm::dvec2 p = xy(t.p[e]), q = xy(t.p[(e + 1) % 3]);
      if ((orient2d(p, q, a) > 0) == (orient2d(p, q, b) > 0)) continue;
      if ((side * orient2d(a, b, p) > 0) == (side * orient2d(a, b, q) > 0)) continue;
      const double tc = crossing_parameter(a, b, p, q);
      if (std::abs(da + tc * (db - da)) <=
          ProjectedScene::depth_tolerance(s.a.z + tc * (s.b.z - s.a.z)))
        return;
    }
    const double tp = da / (da - db);
    if (covers(t, a + tp * (b - a))) events_.push_back({tp, da < db ? 1 : -1});
  };
  if (s.face0 >= 0)
    scene.intersecting_grid.for_each_near_segment(
        a, b, [&](std::uint32_t i) { piercing(scene.intersecting[i]); });
  else
    scene.grid.for_each_near_segment_below(a, b, far, piercing);
  std::sort(events_.begin(), events_.end(),
            [](const Event& x, const Event& y) { return x.t < y.t; });

  // 3. The QI at one point: carried across the vertex from the edge before,
  // or by a ray test in the middle of the longest stretch without events.
  // Events within kVertexWindow of a shared vertex belong to the faces around
  // it, which the carried count accounts for.
  int qi = 0;
  std::size_t after = 0;  // events before the point
  bool carried = false;
  if (s.continues && carry_.valid && s.vertex_a == carry_.vertex && !undecided_a) {
    int before = 0, now = 0;
    if (faces_around_hiding(scene, carry_.vertex, carry_.segment.b, carry_.segment.a,
                            carry_.segment, before) &&
        faces_around_hiding(scene, s.vertex_a, s.a, s.b, s, now) && carry_.qi - before + now >= 0) {
      qi = carry_.qi - before + now;
      while (after < events_.size() && events_[after].t < kVertexWindow) ++after;
      carried = true;
    }
  }
  if (!carried) {
    double best_gap = -1.0, sample = 0.5;
    for (std::size_t k = 0; k <= events_.size(); ++k) {
      const double lo = k == 0 ? 0.0 : events_[k - 1].t;
      const double hi = k == events_.size() ? 1.0 : events_[k].t;
      if (hi - lo > best_gap) {
        best_gap = hi - lo;
        sample = lo + 0.381966011250105 *
                          (hi - lo);  // off-centre: symmetric scenes put vertices at midpoints
        after = k;
      }
    }
    const glm::dvec3 point = s.a + sample * (s.b - s.a);
    const glm::dvec2 q = xy(point), along = b - a;
    const glm::dvec2 left = double(side) * glm::dvec2(-along.y, along.x);
    const double tol = ProjectedScene::depth_tolerance(point.z);
    scene.grid.for_each_at_point_below(q, point.z, [&](std::uint32_t i) {
      const ProjectedTriangle& t = triangles[i];
      if (t.face == s.face0 || t.face == s.face1) return;
      if (point.z - t.depth_at(q) > tol && covers_left_of(t, q, left, along)) ++qi;
    });
    ++ray_tests_;
  }

  // 4. Propagate.
  runs_from_events(after, qi, runs);
  const std::size_t m = events_.size();
  const std::vector<int>& values = value_buffer_;
  // 5. What the next edge of a chain needs: the QI just before the far end.
  carry_.valid = s.vertex_b >= 0 && !undecided_b;
  if (carry_.valid) {
    std::size_t k = 0;
    while (k < m && events_[k].t < 1.0 - kVertexWindow) ++k;
    carry_.qi = values[k];
    carry_.vertex = s.vertex_b;
    carry_.segment = s;
  }
}

void AppelScratch::new_round(const ProjectedScene& scene) {
  if (triangle_stamp_.size() < scene.triangles.size())
    triangle_stamp_.assign(scene.triangles.size(), 0);
  if (edge_stamp_.size() < scene.coverage_edges.size())
    edge_stamp_.assign(scene.coverage_edges.size(), 0);
  if (++round_ == 0) {
    std::fill(triangle_stamp_.begin(), triangle_stamp_.end(), 0);
    std::fill(edge_stamp_.begin(), edge_stamp_.end(), 0);
    round_ = 1;
  }
}

void AppelScratch::runs_from_events(std::size_t after, int qi, std::vector<QiRun>& runs) {
  // The QI of the stretch between event k-1 and event k, from stretch `after`.
  const std::size_t m = events_.size();
  std::vector<int>& values = value_buffer_;
  values.assign(m + 1, 0);
  values[after] = qi;
  for (std::size_t k = after; k < m; ++k) values[k + 1] = values[k] + events_[k].delta;
  for (std::size_t k = after; k > 0; --k) values[k - 1] = values[k] - events_[k - 1].delta;
  for (std::size_t k = 0; k <= m; ++k) {
    const double lo = k == 0 ? 0.0 : events_[k - 1].t;
    const double hi = k == m ? 1.0 : events_[k].t;
    if (!runs.empty() && runs.back().qi == values[k]) {
      runs.back().t1 = hi;
      continue;
    }
    runs.push_back({lo, hi, values[k]});
  }
}

void AppelScratch::trace_by_triangles(const ProjectedScene& scene, const ProjectedSegment& s,
                                      std::vector<QiRun>& runs) {
  // The definition, triangle by triangle: each nearby triangle of another face
  // hides the part of the segment that lies in its closed projection and
  // strictly behind its plane, one interval of t; the QI is the number of
  // intervals over each point.
  runs.clear();
  events_.clear();
  new_round(scene);
  const glm::dvec2 a = xy(s.a), b = xy(s.b);
  const double tol_a = ProjectedScene::depth_tolerance(s.a.z);
  const double tol_b = ProjectedScene::depth_tolerance(s.b.z);
  int qi = 0;  // at the start
  scene.grid.for_each_near_segment_below(a, b, std::max(s.a.z, s.b.z), [&](std::uint32_t k) {
    if (triangle_stamp_[k] == round_) return;
    triangle_stamp_[k] = round_;
    const ProjectedTriangle& t = scene.triangles[k];
    if (t.face == s.face0 || t.face == s.face1) return;
    // Behind the plane: [lo, hi].
    const double da = s.a.z - t.depth_at(a), db = s.b.z - t.depth_at(b);
    const bool behind_a = da > tol_a, behind_b = db > tol_b;
    if (!behind_a && !behind_b) return;
    double lo = 0.0, hi = 1.0;
    if (behind_a != behind_b) {
      const double tp = std::clamp(da / (da - db), 0.0, 1.0);
      (behind_a ? hi : lo) = tp;
    }
    // In the closed projection: cut by each edge's half-plane.
    for (int e = 0; e < 3 && lo < hi; ++e) {
      const glm::dvec2 p = xy(t.p[e]), q = xy(t.p[(e + 1) % 3]);
      const int oa = orient2d(p, q, a), ob = orient2d(p, q, b);
      if (oa >= 0 && ob >= 0) continue;
      if (oa < 0 && ob < 0) return;
      const double tc = crossing_parameter(a, b, p, q);
      if (oa < 0)
        lo = std::max(lo, tc);
      else
        hi = std::min(hi, tc);
    }
    if (!(lo < hi)) return;
    if (lo > 0.0)
      events_.push_back({lo, 1});
    else
      ++qi;
    if (hi < 1.0) events_.push_back({hi, -1});
  });
  // The QI at the start holds until the first event.
  std::sort(events_.begin(), events_.end(),
            [](const Event& x, const Event& y) { return x.t < y.t; });
  runs_from_events(0, qi, runs);
}

LineDrawing draw_appel(const ProjectedScene& scene, std::span<const WorldSegment> segments,
                       bool keep_hidden) {
  LineDrawing drawing = trace_segments(scene.view, segments, keep_hidden, [&scene] {
    auto scratch = std::make_shared<AppelScratch>();
    auto qi = std::make_shared<std::vector<QiRun>>();
    return SegmentVisibility(
        [&scene, scratch, qi](const ProjectedSegment& s, std::vector<VisibilityRun>& runs) {
          scratch->quantitative_invisibility(scene, s, *qi);
          for (const QiRun& r : *qi) {
            const bool hidden = r.qi > 0;
            if (!runs.empty() && runs.back().hidden == hidden)
              runs.back().t1 = r.t1;
            else
              runs.push_back({r.t0, r.t1, hidden});
          }
        });
  });
  drawing.stats.occluders = scene.triangles.size();
  drawing.stats.culled_faces = static_cast<std::size_t>(scene.culled_faces);
  return drawing;
}

LineDrawing draw_appel(const World& world, const View& view, const HlrOptions& options) {
  const ProjectedScene scene =
      project_scene(*world.mesh, view, with_components(world, options.scene));
  auto segments = world_lines(world, scene.facing, options.edges);
  std::vector<std::string> layers = world.layers;
  if (options.hatch) add_hatching(world, scene, *options.hatch, segments, layers);
  LineDrawing drawing = draw_appel(scene, segments, options.keep_hidden);
  drawing.layers = std::move(layers);
  return drawing;
}

LineDrawing draw_appel(const meshing::Polyhedron& mesh, const View& view,
                       const HlrOptions& options) {
  return draw_appel(borrow_world(mesh), view, options);
}

}  // namespace sightline::visibility
