// Watkins' scan-line algorithm (Watkins, "A Real Time Visible Surface
// Algorithm", 1970; Foley et al. 15.6, with the polygon table's in/out flags).
//   1. The edge table: every non-horizontal triangle edge, filed under the
//      first row whose centre it reaches (the fill rule's half-open y range).
//   2. Per row: move the row's new edges into the active edge table, drop the
//      edges that end, compute each crossing x and keep the table sorted by x.
//   3. Walk the crossings left to right, flipping each polygon's in/out flag;
//      between two crossings lies a span of pixel centres covered by exactly
//      the polygons that are in.
//   4. For a span, the nearest polygon at its first and last centre (depths
//      from the plane equations). The same at both ends: it is the nearest
//      along the whole span (depth is linear). Different (the polygons
//      penetrate): cut the span where the two planes cross and go back to 4
//      for each part.
#include "visibility/watkins_scanline.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/progress.h"
#include "visibility/scan_convert.h"

namespace sightline::visibility {

namespace {

struct ActiveEdge {
  ScanEdge edge;
  std::uint32_t polygon;
  double x = 0.0;
};

struct Watkins {
  const ProjectedScene& scene;
  VisibilityBuffer& buffer;
  std::vector<std::uint32_t> in;      // the polygons whose flag is in
  std::vector<std::int32_t> in_slot;  // per polygon: its place in `in`, -1 when out
  std::uint64_t spans = 0, span_splits = 0, depth_evaluations = 0;

  void flip(std::uint32_t p) {
    if (in_slot[p] < 0) {
      in_slot[p] = static_cast<std::int32_t>(in.size());
      in.push_back(p);
    } else {
      const std::int32_t slot = in_slot[p];
      in[slot] = in.back();
      in_slot[in[slot]] = slot;
      in.pop_back();
      in_slot[p] = -1;
    }
  }

  // The nearest polygon that is in at centre (x + 1/2, yc); ties to the lower index.
  std::uint32_t nearest(int x, double yc) {
    std::uint32_t best = in[0];
    double best_z = scene.triangles[best].depth_at({x + 0.5, yc});
    for (std::size_t i = 1; i < in.size(); ++i) {
      const double z = scene.triangles[in[i]].depth_at({x + 0.5, yc});
      if (z < best_z || (z == best_z && in[i] < best)) {
        best = in[i];
        best_z = z;
      }
    }
    depth_evaluations += in.size();
    return best;
  }

  void paint(int row, int x0, int x1, std::uint32_t p) {
    const ProjectedTriangle& t = scene.triangles[p];
    for (int x = x0; x < x1; ++x) {
      buffer.triangle[buffer.index(x, row)] = static_cast<std::int32_t>(p);
      buffer.depth[buffer.index(x, row)] = t.depth_at({x + 0.5, row + 0.5});
    }
  }

  // 4. The span of centres [x0, x1) on a row.
  void span(int row, int x0, int x1) {
    const double yc = row + 0.5;
    while (x0 < x1) {
      const std::uint32_t a = nearest(x0, yc);
      if (x1 - x0 == 1) return paint(row, x0, x1, a);
      const std::uint32_t b = nearest(x1 - 1, yc);
      if (a == b) return paint(row, x0, x1, a);
      // a is nearest at the first centre, b at the last: their planes cross
      // along the row at dx = (zb - za) / (dza/dx - dzb/dx) after the first
      // centre. Cut the span after that point; each part is looked at again.
      ++span_splits;
      const ProjectedTriangle &ta = scene.triangles[a], &tb = scene.triangles[b];
      const double za = ta.depth_at({x0 + 0.5, yc}), zb = tb.depth_at({x0 + 0.5, yc});
      const double slope = ta.plane.x - tb.plane.x;
      const double dx = slope > 0.0 ? (zb - za) / slope : 0.0;
      const int m = x0 + 1 + static_cast<int>(std::clamp(std::floor(dx), 0.0, double(x1 - x0 - 2)));
      span(row, x0, m);
      x0 = m;
    }
  }
};

}  // namespace

VisibilityBuffer solve_watkins_scanline(const ProjectedScene& scene, SolverStats& stats) {
  const Camera& camera = scene.view.camera;
  VisibilityBuffer buffer(camera.width, camera.height);
  const int rows = camera.height;
  // 1. The edge table.
  std::vector<std::vector<ActiveEdge>> edge_table(rows);
  for (std::size_t k = 0; k < scene.triangles.size(); ++k) {
    const ProjectedTriangle& t = scene.triangles[k];
    for (int e = 0; e < 3; ++e) {
      const glm::dvec2 a(t.p[e]), b(t.p[(e + 1) % 3]);
      if (!(a.y != b.y)) continue;  // horizontal, or not finite
      const ScanEdge edge(a, b);
      const int first = first_center_at_or_after(edge.y0, 0, rows);
      const int last = first_center_at_or_after(edge.y1, 0, rows);
      if (first < last) edge_table[first].push_back({edge, static_cast<std::uint32_t>(k)});
    }
  }
  Watkins w{scene, buffer, {}, std::vector<std::int32_t>(scene.triangles.size(), -1)};
  std::vector<ActiveEdge> active;
  std::uint64_t active_edges = 0;
  core::ProgressTask progress("scanline solver", rows);
  for (int row = 0; row < rows; ++row, progress.advance()) {
    const double yc = row + 0.5;
    // 2. The active edge table, in x order: the edges that stay by insertion
    //    sort (their order changes little from row to row), the row's new
    //    edges sorted on their own and merged in (inserting them one by one
    //    would cost active x new moves a row on a finely tessellated scene).
    active.erase(std::remove_if(active.begin(), active.end(),
                                [&](const ActiveEdge& e) { return !e.edge.active(yc); }),
                 active.end());
    for (auto& e : active) e.x = e.edge.x_at(yc);
    for (std::size_t i = 1; i < active.size(); ++i)
      for (std::size_t j = i; j > 0 && active[j].x < active[j - 1].x; --j)
        std::swap(active[j], active[j - 1]);
    auto& arriving = edge_table[row];
    for (auto& e : arriving) e.x = e.edge.x_at(yc);
    const auto by_x = [](const ActiveEdge& a, const ActiveEdge& b) { return a.x < b.x; };
    std::stable_sort(arriving.begin(), arriving.end(), by_x);
    const auto staying = static_cast<std::ptrdiff_t>(active.size());
    active.insert(active.end(), arriving.begin(), arriving.end());
    std::inplace_merge(active.begin(), active.begin() + staying, active.end(), by_x);
    std::vector<ActiveEdge>().swap(arriving);
    active_edges += active.size();
    // 3. The crossings and the spans between them.
    for (std::size_t i = 0; i < active.size(); ++i) {
      w.flip(active[i].polygon);
      if (w.in.empty() || i + 1 == active.size()) continue;
      const int x0 = first_center_at_or_after(active[i].x, 0, camera.width);
      const int x1 = first_center_at_or_after(active[i + 1].x, 0, camera.width);
      if (x0 < x1) {
        ++w.spans;
        w.span(row, x0, x1);
      }
    }
  }
  stats.add("rows", static_cast<std::uint64_t>(rows));
  stats.add("active_edges", active_edges);
  stats.add("spans", w.spans);
  stats.add("span_splits", w.span_splits);
  stats.add("depth_evaluations", w.depth_evaluations);
  return buffer;
}

}  // namespace sightline::visibility
