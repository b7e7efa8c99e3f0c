// Depth sort (Newell, Newell and Sancha, "A Solution to the Hidden Surface
// Problem", 1972; Foley et al. 15.5.1), in the perspective-normalized space,
// where the view is a parallel projection along the depth axis.
//   1. Sort the polygons by their farthest depth, farthest first.
//   2. Take the first polygon P; every polygon Q whose depth range overlaps
//      P's must pass one of the tests, in order: (1) x extents disjoint,
//      (2) y extents disjoint, (3) P wholly behind Q's plane, (4) Q wholly in
//      front of P's plane, (5) projections disjoint.
//   3. If Q fails all five and has not been moved before, and Q can be
//      painted first (Q wholly behind P's plane, or P wholly in front of Q's
//      plane), move Q ahead of P, mark it, and go back to 2.
//   4. Otherwise the order is cyclic or the polygons penetrate: split Q by
//      P's plane (or P by Q's) and put the pieces back in the sorted list.
//   5. When every Q passes, paint P (scan conversion with the shared fill
//      rule, over what is there) and remove it.
#include "visibility/depth_sort.h"

#include <set>
#include <vector>

#include "core/progress.h"
#include "visibility/polygon_piece.h"

namespace sightline::visibility {

namespace {

struct DepthSort {
  const ProjectedScene& scene;
  std::vector<PolygonPiece> pieces{};
  std::vector<char> marked{};
  // Progress: each piece's share of the work, 1 for a triangle, split
  // between the parts of a split; done when the piece is painted.
  std::vector<double> share{};
  core::ProgressTask progress{"depth-sort solver", static_cast<double>(scene.triangles.size())};
  // The sorted list (farthest depth first) and the polygons moved ahead of
  // it, the last moved on top.
  std::set<std::pair<double, std::uint32_t>> sorted{};
  std::vector<std::uint32_t> moved{};
  std::uint64_t comparisons = 0, tests[5] = {0, 0, 0, 0, 0}, moves = 0, splits = 0, unresolved = 0;

  glm::dvec3 plane(std::uint32_t i) const { return scene.triangles[pieces[i].triangle].plane; }

  void insert(PolygonPiece piece, double work = 1.0) {
    const auto id = static_cast<std::uint32_t>(pieces.size());
    sorted.insert({-piece.z_max, id});
    pieces.push_back(std::move(piece));
    marked.push_back(0);
    share.push_back(work);
  }
  void remove(std::uint32_t id) {
    if (!moved.empty() && moved.back() == id) {
      moved.pop_back();
      return;
    }
    if (sorted.erase({-pieces[id].z_max, id}) == 0)
      moved.erase(std::find(moved.begin(), moved.end(), id));
  }

  // 2. Whether P can be painted before Q (P hides nothing of Q).
  bool may_paint_before(std::uint32_t p, std::uint32_t q) {
    const PolygonPiece &P = pieces[p], &Q = pieces[q];
    if (++comparisons % 65536 == 0)
      check_solver_work("depth-sort", comparisons, kMaxSolverWork, "polygon comparisons",
                        scene.triangles.size());
    if (P.box.hi.x <= Q.box.lo.x || Q.box.hi.x <= P.box.lo.x) return ++tests[0], true;
    if (P.box.hi.y <= Q.box.lo.y || Q.box.hi.y <= P.box.lo.y) return ++tests[1], true;
    const PlaneSide p_side = plane_side(P, plane(q));
    if (p_side == PlaneSide::back || p_side == PlaneSide::on) return ++tests[2], true;
    const PlaneSide q_side = plane_side(Q, plane(p));
    if (q_side == PlaneSide::front || q_side == PlaneSide::on) return ++tests[3], true;
    if (projections_disjoint(P, Q)) return ++tests[4], true;
    return false;
  }

  // 4. Splits a by b's plane into pieces put back in the list; false when a
  //    does not reach across that plane.
  bool split(std::uint32_t a, std::uint32_t b) {
    if (plane_side(pieces[a], plane(b)) != PlaneSide::both) return false;
    PolygonPiece front, back;
    split_by_plane(pieces[a], plane(b), front, back);
    remove(a);
    check_solver_work("depth-sort", ++splits, max_solver_splits(scene.triangles.size()), "splits",
                      scene.triangles.size());
    const int parts = (front.p.size() >= 3) + (back.p.size() >= 3);
    if (parts == 0) progress.advance(share[a]);
    if (front.p.size() >= 3) insert(std::move(front), share[a] / parts);
    if (back.p.size() >= 3) insert(std::move(back), share[a] / parts);
    return true;
  }

  void run(VisibilityBuffer& buffer, std::uint64_t& painted) {
    while (!sorted.empty() || !moved.empty()) {
      const std::uint32_t p = moved.empty() ? sorted.begin()->second : moved.back();
      const PolygonPiece& P = pieces[p];
      std::uint32_t blocker = p;
      auto check = [&](std::uint32_t q) {
        if (q == p || may_paint_before(p, q)) return true;
        blocker = q;
        return false;
      };
      bool clear = true;
      for (std::uint32_t q : moved)
        if (!(clear = check(q))) break;
      if (clear)
        for (auto it = sorted.begin(); it != sorted.end() && -it->first > P.z_min; ++it)
          if (!(clear = check(it->second))) break;
      if (!clear) {
        const std::uint32_t q = blocker;
        // 3. Q ahead of P, when it can go first and has not moved before.
        const PlaneSide q_side = plane_side(pieces[q], plane(p));
        const PlaneSide p_side = plane_side(pieces[p], plane(q));
        const bool q_first = q_side == PlaneSide::back || p_side == PlaneSide::front;
        if (q_first && !marked[q]) {
          remove(q);
          moved.push_back(q);
          marked[q] = 1;
          ++moves;
          continue;
        }
        // 4. A cycle, or penetration: split.
        if (split(q, p) || split(p, q)) continue;
        ++unresolved;
      }
      // 5. Paint P.
      painted += paint_piece(scene, pieces[p], buffer);
      remove(p);
      progress.advance(share[p]);
    }
  }
};

}  // namespace

VisibilityBuffer solve_depth_sort(const ProjectedScene& scene, SolverStats& stats) {
  const Camera& camera = scene.view.camera;
  VisibilityBuffer buffer(camera.width, camera.height);
  DepthSort d{scene};
  // 1. The sorted list.
  d.pieces.reserve(scene.triangles.size());
  d.share.reserve(scene.triangles.size());
  for (std::size_t k = 0; k < scene.triangles.size(); ++k)
    d.insert(whole_triangle(scene, static_cast<std::uint32_t>(k)));
  std::uint64_t painted = 0;
  d.run(buffer, painted);
  stats.add("polygons", d.pieces.size());
  stats.add("comparisons", d.comparisons);
  for (int i = 0; i < 5; ++i) stats.add("test" + std::to_string(i + 1), d.tests[i]);
  stats.add("moves", d.moves);
  stats.add("splits", d.splits);
  stats.add("painted_px", painted);
  stats.add("unresolved", d.unresolved);
  return buffer;
}

}  // namespace sightline::visibility
