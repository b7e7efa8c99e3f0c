// Chaining line pieces into plotter-ready polylines.
//  1. Merge: pieces on one line (same direction and offset, within a tolerance)
//     whose parameter intervals overlap become one piece, and so do pieces of
//     one kind that touch.
//  2. Drop pieces shorter than the minimum length.
//  3. Chain: from every end point where the number of pieces is not two, then
//     around the remaining cycles, walk from piece to piece through shared end
//     points, keeping to one edge kind.
//  4. Order: start at the origin, then repeatedly take the unused polyline with
//     the end point nearest to the pen (either end, reversing if needed), found
//     in a grid of end points.
#include "visibility/chain_polylines.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numbers>

#include "core/progress.h"

namespace sightline::visibility {

namespace {

struct Line {
  double angle;   // direction in [0, pi)
  double offset;  // signed distance of the line from the origin
  double t0, t1;  // interval along the direction
  EdgeKind kind;
};

std::vector<LinePiece> merge_overlaps(std::span<const LinePiece> pieces, double tolerance) {
  const int layer = pieces.empty() ? -1 : pieces.front().layer;
  std::vector<Line> lines;
  lines.reserve(pieces.size());
  for (const LinePiece& p : pieces) {
    glm::dvec2 d = p.b - p.a;
    const double length = glm::length(d);
    if (!(length > 0.0)) continue;
    d /= length;
    if (d.y < 0.0 || (d.y == 0.0 && d.x < 0.0)) d = -d;
    double angle = std::atan2(d.y, d.x);
    if (angle >= std::numbers::pi) angle -= std::numbers::pi;
    const double offset = d.x * p.a.y - d.y * p.a.x;
    const double ta = glm::dot(d, p.a), tb = glm::dot(d, p.b);
    lines.push_back({angle, offset, std::min(ta, tb), std::max(ta, tb), p.kind});
  }
  std::sort(lines.begin(), lines.end(), [](const Line& x, const Line& y) {
    if (x.angle != y.angle) return x.angle < y.angle;
    if (x.offset != y.offset) return x.offset < y.offset;
    return x.t0 < y.t0;
  });
  std::vector<LinePiece> out;
  std::vector<Line> group;
  auto flush = [&] {
    std::sort(group.begin(), group.end(), [](const Line& x, const Line& y) { return x.t0 < y.t0; });
    const Line& ref = group.front();
    const glm::dvec2 d(std::cos(ref.angle), std::sin(ref.angle));
    const glm::dvec2 n(-d.y, d.x);
    // Pieces that overlap become one (of the most telling kind); pieces that
    // only touch join when they are of one kind.
    for (std::size_t i = 0; i < group.size();) {
      double t0 = group[i].t0, t1 = group[i].t1;
      EdgeKind kind = group[i].kind;
      std::size_t j = i + 1;
      for (; j < group.size(); ++j) {
        const bool overlaps = group[j].t0 < t1 - tolerance;
        const bool touches = group[j].t0 <= t1 + tolerance;
        if (!overlaps && !(touches && group[j].kind == kind)) break;
        t1 = std::max(t1, group[j].t1);
        kind = std::min(kind, group[j].kind);
      }
      out.push_back({ref.offset * n + t0 * d, ref.offset * n + t1 * d, kind, 0.0, 0.0, layer});
      i = j;
    }
    group.clear();
  };
  const double angle_tolerance = 1e-9;
  for (const Line& l : lines) {
    if (!group.empty() && (l.angle - group.front().angle > angle_tolerance ||
                           std::abs(l.offset - group.front().offset) > tolerance))
      flush();
    group.push_back(l);
  }
  if (!group.empty()) flush();
  return out;
}

struct PointKey {
  long long x, y;
  bool operator==(const PointKey&) const = default;
};
double travel(std::span<const Polyline> polylines) {
  double total = 0.0;
  glm::dvec2 pen(0.0);
  for (const auto& p : polylines) {
    total += glm::length(p.points.front() - pen);
    pen = p.points.back();
  }
  return total;
}

// Steps 1-4 for the pieces of one layer.
std::vector<Polyline> chain_layer(std::span<const LinePiece> pieces_in, const ChainOptions& options,
                                  ChainReport* report) {
  // The pen's travel over the pieces as they came, each drawn a to b.
  double before = 0.0;
  {
    glm::dvec2 pen(0.0);
    for (const LinePiece& p : pieces_in) {
      before += glm::length(p.a - pen);
      pen = p.b;
    }
  }
  // Progress: steps 1-3 are the first half, the ordering the second.
  core::ProgressTask progress("chaining lines", 2.0);
  // 1. Merge overlaps; 2. drop short pieces.
  std::vector<LinePiece> merged = merge_overlaps(pieces_in, options.join_distance);
  const std::size_t after_merge = merged.size();
  std::erase_if(merged,
                [&](const LinePiece& p) { return glm::length(p.b - p.a) < options.min_length; });

  // 3. Chain through shared end points (snapped to the join distance).
  const double snap = std::max(options.join_distance, 1e-12);
  auto key = [&](const glm::dvec2& p) {
    return PointKey{std::llround(p.x / snap), std::llround(p.y / snap)};
  };
  // The pieces at each end point: piece ends sorted by their snapped point,
  // one run per point (group_of names an end's run).
  const int count = static_cast<int>(merged.size());
  std::vector<std::pair<PointKey, int>> ends(2 * std::size_t(count));
  for (int i = 0; i < count; ++i) {
    ends[2 * std::size_t(i)] = {key(merged[i].a), 2 * i};
    ends[2 * std::size_t(i) + 1] = {key(merged[i].b), 2 * i + 1};
  }
  std::sort(ends.begin(), ends.end(), [](const auto& l, const auto& r) {
    return l.first.x != r.first.x   ? l.first.x < r.first.x
           : l.first.y != r.first.y ? l.first.y < r.first.y
                                    : l.second < r.second;
  });
  std::vector<int> group_of(ends.size()), group_start{0};
  for (std::size_t k = 0; k < ends.size(); ++k) {
    if (k > 0 && !(ends[k].first == ends[k - 1].first)) group_start.push_back(int(k));
    group_of[std::size_t(ends[k].second)] = int(group_start.size()) - 1;
  }
  group_start.push_back(int(ends.size()));
  auto group_size = [&](int end) {
    const int g = group_of[std::size_t(end)];
    return group_start[g + 1] - group_start[g];
  };
  std::vector<char> used(merged.size(), 0);
  std::vector<Polyline> polylines;
  enum class Start { at_a, at_b };  // the end of the first piece the walk starts from
  auto walk = [&](int first, Start start) {
    const bool from_a = start == Start::at_a;
    Polyline line;
    line.kind = merged[first].kind;
    // `tail` is the piece end at the line's current end.
    int tail = 2 * first + (from_a ? 1 : 0);
    line.points = {from_a ? merged[first].a : merged[first].b,
                   from_a ? merged[first].b : merged[first].a};
    used[first] = 1;
    for (;;) {
      int next = -1;
      const int g = group_of[std::size_t(tail)];
      for (int k = group_start[g]; k < group_start[g + 1]; ++k) {
        const int j = ends[std::size_t(k)].second / 2;
        if (!used[j] && merged[j].kind == line.kind) {
          next = ends[std::size_t(k)].second;
          break;
        }
      }
      if (next < 0) break;
      used[next / 2] = 1;
      // Enter the next piece at `next`, leave through its other end.
      tail = next ^ 1;
      line.points.push_back(tail % 2 ? merged[next / 2].b : merged[next / 2].a);
    }
    polylines.push_back(std::move(line));
  };
  for (int i = 0; i < count; ++i) {
    if (used[i]) continue;
    if (group_size(2 * i) != 2)
      walk(i, Start::at_a);
    else if (group_size(2 * i + 1) != 2)
      walk(i, Start::at_b);
  }
  for (int i = 0; i < count; ++i)
    if (!used[i]) walk(i, Start::at_a);
  progress.advance();

  // 4. Order greedily by nearest end point, through a grid of end points.
  if (options.order_for_pen && polylines.size() > 1) {
    glm::dvec2 lo(1e300), hi(-1e300);
    for (const auto& p : polylines)
      for (const auto& q : {p.points.front(), p.points.back()}) {
        lo = glm::min(lo, q);
        hi = glm::max(hi, q);
      }
    const int n = static_cast<int>(polylines.size());
    const int side = std::max(1, static_cast<int>(std::sqrt(double(n))));
    const glm::dvec2 extent = glm::max(hi - lo, glm::dvec2(1e-9));
    // Clamped as doubles: a point beyond the end points' box (the pen's
    // start) gives a ratio beyond int.
    auto cell_along = [&](double ratio) {
      const double c = ratio * side;
      return c >= side - 1 ? side - 1 : c > 0.0 ? static_cast<int>(c) : 0;  // NaN: 0
    };
    auto cell_of = [&](const glm::dvec2& q) {
      return glm::ivec2(cell_along((q.x - lo.x) / extent.x), cell_along((q.y - lo.y) / extent.y));
    };
    std::vector<std::vector<int>> cells(static_cast<std::size_t>(side) * side);
    for (int i = 0; i < n; ++i)
      for (int e = 0; e < 2; ++e) {
        const glm::ivec2 c = cell_of(e ? polylines[i].points.back() : polylines[i].points.front());
        cells[static_cast<std::size_t>(c.y) * side + c.x].push_back(2 * i + e);
      }
    std::vector<char> taken(n, 0);
    std::vector<Polyline> ordered;
    ordered.reserve(n);
    glm::dvec2 pen(0.0);
    const double cell_w = std::min(extent.x, extent.y) / side;
    constexpr int kReportEvery = 1024;  // polylines
    for (int k = 0; k < n; ++k) {
      if (k % kReportEvery == kReportEvery - 1) progress.advance(double(kReportEvery) / n);
      const glm::ivec2 c = cell_of(pen);
      int best = -1;
      double best_d = 1e300;
      for (int r = 0; r <= side; ++r) {
        // Cells in the ring at Chebyshev distance r around the pen's cell.
        for (int y = c.y - r; y <= c.y + r; ++y) {
          if (y < 0 || y >= side) continue;
          const bool edge_row = y == c.y - r || y == c.y + r;
          for (int x = c.x - r; x <= c.x + r; x += edge_row ? 1 : 2 * r) {
            if (x >= 0 && x < side) {
              std::vector<int>& list = cells[static_cast<std::size_t>(y) * side + x];
              std::erase_if(list, [&](int id) { return taken[id / 2] != 0; });
              for (int id : list) {
                const auto& p = polylines[id / 2].points;
                const double d = glm::length((id % 2 ? p.back() : p.front()) - pen);
                if (d < best_d) {
                  best_d = d;
                  best = id;
                }
              }
            }
            if (r == 0) break;
          }
        }
        // Anything found is the nearest once the next ring cannot hold nearer.
        if (best >= 0 && best_d <= r * cell_w) break;
      }
      taken[best / 2] = 1;
      Polyline p = std::move(polylines[best / 2]);
      if (best % 2) std::reverse(p.points.begin(), p.points.end());
      pen = p.points.back();
      ordered.push_back(std::move(p));
    }
    polylines = std::move(ordered);
  }
  if (report) {
    report->pieces_in = pieces_in.size();
    report->pieces_merged = pieces_in.size() - after_merge;
    report->pieces_dropped = after_merge - merged.size();
    report->polylines = polylines.size();
    report->travel_before = before;
    report->travel_after = travel(polylines);
  }
  for (Polyline& p : polylines) p.layer = pieces_in.empty() ? -1 : pieces_in.front().layer;
  return polylines;
}

}  // namespace

std::vector<Polyline> chain_polylines(std::span<const LinePiece> pieces,
                                      const ChainOptions& options, ChainReport* report) {
  const bool one_layer = std::all_of(pieces.begin(), pieces.end(), [&](const LinePiece& p) {
    return p.layer == pieces.front().layer;
  });
  if (one_layer) return chain_layer(pieces, options, report);
  // Each layer (pen) on its own, in order of layer: pieces of two layers are
  // never merged or chained together.
  std::vector<LinePiece> sorted(pieces.begin(), pieces.end());
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const LinePiece& a, const LinePiece& b) { return a.layer < b.layer; });
  std::vector<Polyline> out;
  ChainReport total;
  for (std::size_t i = 0; i < sorted.size();) {
    std::size_t j = i;
    while (j < sorted.size() && sorted[j].layer == sorted[i].layer) ++j;
    ChainReport part;
    auto lines = chain_layer(std::span(sorted).subspan(i, j - i), options, &part);
    total.pieces_merged += part.pieces_merged;
    total.pieces_dropped += part.pieces_dropped;
    std::move(lines.begin(), lines.end(), std::back_inserter(out));
    i = j;
  }
  if (report) {
    double before = 0.0;
    glm::dvec2 pen(0.0);
    for (const LinePiece& p : pieces) {
      before += glm::length(p.a - pen);
      pen = p.b;
    }
    total.pieces_in = pieces.size();
    total.polylines = out.size();
    total.travel_before = before;
    total.travel_after = travel(out);
    *report = total;
  }
  return out;
}

}  // namespace sightline::visibility
