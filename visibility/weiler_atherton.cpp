// Weiler and Atherton, "Hidden Surface Removal Using Polygon Area Sorting",
// 1977 (Foley et al. 15.7.2), in the perspective-normalized space. The
// pieces are convex, so clipping one by another's projection is a cut by
// each of the clip polygon's edge lines in turn: what lies outside an edge is
// an outside piece, what is inside every edge the inside piece.
//   1. Sort the polygons by their nearest depth; the nearest is the clip
//      polygon C.
//   2. Clip every polygon whose projection meets C's into its inside and
//      outside parts; the inside list holds C and the inside parts.
//   3. In the inside list, a piece behind C's plane is hidden; one reaching
//      across it is split by it, its back part hidden; the pieces in front of
//      C remain.
//   4. None remains: C is visible. Otherwise the remaining piece nearest the
//      eye becomes the clip polygon over C and the remaining pieces, and steps
//      2-4 are applied to that list recursively.
//   5. The outside list goes back to step 1 (by nearest depth) until it is empty.
//   6. Paint the visible pieces.
#include "visibility/weiler_atherton.h"

#include <algorithm>
#include <set>
#include <vector>

#include "core/progress.h"
#include "visibility/polygon_piece.h"

namespace sightline::visibility {

namespace {

constexpr int kMaxRecursion = 4096;

double doubled_area(const PolygonPiece& piece) {
  double area = 0.0;
  const std::size_t n = piece.p.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto &a = piece.p[i], &b = piece.p[(i + 1) % n];
    area += a.x * b.y - a.y * b.x;
  }
  return area;
}

// Whether a piece has any area to paint.
bool has_area(const PolygonPiece& piece) {
  if (piece.p.size() < 3) return false;
  const double scale = (piece.box.hi.x - piece.box.lo.x) * (piece.box.hi.y - piece.box.lo.y);
  const double area = std::abs(doubled_area(piece));
  return area > 1e-12 * scale && area > 1e-18;
}

// The projected area of the pieces, overlaps counted as often as they overlap.
double total_area(const std::vector<PolygonPiece>& pieces) {
  double area = 0.0;
  for (const auto& piece : pieces) area += std::abs(doubled_area(piece));
  return 0.5 * area;
}

struct WeilerAtherton {
  const ProjectedScene& scene;
  std::vector<PolygonPiece> visible;
  // Progress: the part of the projected area of all polygons that the outer
  // loop has settled (each round takes away the region of its clip polygon).
  core::ProgressTask progress{"weiler-atherton solver", 1.0};
  double remaining_area = 0.0, all_area = 0.0;
  std::uint64_t tests = 0, clips = 0, inside_pieces = 0, outside_pieces = 0, recursions = 0,
                splits = 0, unresolved = 0;

  glm::dvec3 plane(const PolygonPiece& p) const { return scene.triangles[p.triangle].plane; }

  // 2. Clips `p` (taken over) by the projection of `c`: the part inside goes
  //    to `inside` (when it has area), the parts outside are appended to
  //    `outside`.
  void clip(PolygonPiece&& p, const PolygonPiece& c, std::vector<PolygonPiece>& inside,
            std::vector<PolygonPiece>& outside) {
    if (++tests % 65536 == 0)
      check_solver_work("weiler-atherton", tests, kMaxSolverWork / 4, "polygon overlap tests",
                        scene.triangles.size());
    if (!p.box.overlaps(c.box) || projections_disjoint(p, c)) {
      outside.push_back(std::move(p));
      return;
    }
    ++clips;
    const double sign = doubled_area(c) > 0.0 ? 1.0 : -1.0;
    const std::uint32_t triangle = p.triangle;
    PolygonPiece rest = std::move(p), in, out;
    const std::size_t n = c.p.size();
    for (std::size_t e = 0; e < n; ++e) {
      const glm::dvec2 a(c.p[e]), b(c.p[(e + 1) % n]);
      const glm::dvec2 ab = b - a;
      auto offset = [&](const glm::dvec3& q) {
        const double f = sign * (ab.x * (q.y - a.y) - ab.y * (q.x - a.x));
        const double tol = 1e-12 * (std::abs(ab.x) + std::abs(ab.y)) *
                           (std::abs(q.x - a.x) + std::abs(q.y - a.y) + 1.0);
        return std::abs(f) <= tol ? 0.0 : f;  // > 0: inside the edge
      };
      bool any_in = false, any_out = false;
      for (const auto& q : rest.p) {
        const double f = offset(q);
        any_in = any_in || f > 0.0;
        any_out = any_out || f < 0.0;
      }
      if (!any_out) continue;
      if (!any_in) {  // wholly outside this edge (touching it at most)
        outside.push_back(std::move(rest));
        ++outside_pieces;
        return;
      }
      in.p.clear();
      out.p.clear();
      in.triangle = out.triangle = triangle;
      const std::size_t m = rest.p.size();
      for (std::size_t i = 0; i < m; ++i) {
        const glm::dvec3 &u = rest.p[i], &v = rest.p[(i + 1) % m];
        const double fu = offset(u), fv = offset(v);
        if (fu >= 0.0) in.p.push_back(u);
        if (fu <= 0.0) out.p.push_back(u);
        if ((fu < 0.0 && fv > 0.0) || (fu > 0.0 && fv < 0.0)) {
          const glm::dvec3 w = u + (fu / (fu - fv)) * (v - u);
          in.p.push_back(w);
          out.p.push_back(w);
        }
      }
      out.update();
      if (has_area(out)) {
        outside.push_back(out);
        check_solver_work("weiler-atherton", ++outside_pieces,
                          16 * scene.triangles.size() + 4'000'000, "outside pieces",
                          scene.triangles.size());
      }
      in.update();
      rest = in;
    }
    if (has_area(rest)) {
      inside.push_back(std::move(rest));
      ++inside_pieces;
    }
  }

  // 1.-5. The visible parts of the list's region, with list[first] (or, when
  //    first < 0, the piece nearest the eye) as the first clip polygon.
  void process(std::vector<PolygonPiece> list, int first, int level) {
    while (!list.empty()) {
      std::size_t c = 0;
      if (first >= 0) {
        c = static_cast<std::size_t>(first);
        first = -1;
      } else {
        for (std::size_t i = 1; i < list.size(); ++i)
          if (list[i].z_min < list[c].z_min) c = i;
      }
      const PolygonPiece clip_polygon = list[c];
      // 2. Inside and outside.
      std::vector<PolygonPiece> inside, outside;
      for (std::size_t i = 0; i < list.size(); ++i)
        if (i != c) clip(std::move(list[i]), clip_polygon, inside, outside);
      // 3. What lies in front of C inside it.
      std::vector<PolygonPiece> front;
      for (auto& piece : inside) {
        const PlaneSide side = plane_side(piece, plane(clip_polygon));
        if (side == PlaneSide::front) {
          front.push_back(std::move(piece));
        } else if (side == PlaneSide::both) {
          PolygonPiece near_part, far_part;
          split_by_plane(piece, plane(clip_polygon), near_part, far_part);
          ++splits;
          if (has_area(near_part)) front.push_back(std::move(near_part));
        }
      }
      // 4. C visible, or a nearer piece clips again.
      if (front.empty()) {
        visible.push_back(clip_polygon);
      } else if (level >= kMaxRecursion) {
        ++unresolved;
        visible.push_back(clip_polygon);
      } else {
        ++recursions;
        std::size_t nearest = 0;
        for (std::size_t i = 1; i < front.size(); ++i)
          if (front[i].z_min < front[nearest].z_min) nearest = i;
        front.push_back(clip_polygon);
        process(std::move(front), static_cast<int>(nearest), level + 1);
      }
      // 5. The outside list.
      list = std::move(outside);
      if (level == 0 && all_area > 0.0) {
        const double left = total_area(list);
        progress.advance((remaining_area - left) / all_area);
        remaining_area = left;
      }
    }
  }
};

}  // namespace

VisibilityBuffer solve_weiler_atherton(const ProjectedScene& scene, SolverStats& stats) {
  const Camera& camera = scene.view.camera;
  VisibilityBuffer buffer(camera.width, camera.height);
  WeilerAtherton w{scene, {}};
  std::vector<PolygonPiece> all;
  all.reserve(scene.triangles.size());
  for (std::size_t k = 0; k < scene.triangles.size(); ++k)
    all.push_back(whole_triangle(scene, static_cast<std::uint32_t>(k)));
  w.remaining_area = w.all_area = total_area(all);
  w.process(std::move(all), -1, 0);
  // 6. Paint.
  std::uint64_t painted = 0;
  for (const auto& piece : w.visible) painted += paint_piece(scene, piece, buffer);
  stats.add("tests", w.tests);
  stats.add("clips", w.clips);
  stats.add("inside_pieces", w.inside_pieces);
  stats.add("outside_pieces", w.outside_pieces);
  stats.add("recursions", w.recursions);
  stats.add("splits", w.splits);
  stats.add("visible_pieces", w.visible.size());
  stats.add("painted_px", painted);
  stats.add("unresolved", w.unresolved);
  return buffer;
}

}  // namespace sightline::visibility
