// Tessellation of Bezier patches and B-spline surfaces into polyhedra.
// Steps: 1. choose the cells of each patch (uniform, or from the second
// difference bound of Filip, Magedson and Markot 1986, raised until neighbour
// normals agree within the angle); 2. give patches that share a boundary the
// same count along it (union-find over patch directions); 3. sample points and
// surface normals on the grid and emit quads counter-clockwise about
// S_u x S_v; 4. weld, drop degenerate faces, orient outward.
#include "meshing/tessellate_surface.h"

#include "core/input_error.h"
#include "core/progress.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <numeric>
#include <string>

namespace sightline::meshing {

namespace {

constexpr int kMaxCells = 1024;

struct Grid {
  std::vector<double> us, vs;  // parameters of the grid lines
  // Per grid line: whether it is an iso-parameter line (empty: none are).
  std::vector<char> iso_us, iso_vs;
};

// Per line of a grid of spans with `cells` each: whether it is one of the
// lines that divide each span into `iso` parts (none when iso is 0).
std::vector<char> iso_lines(const std::vector<int>& cells, int iso) {
  if (iso <= 0) return {};
  std::vector<char> is_iso{1};
  for (int c : cells)
    for (int i = 1; i <= c; ++i) is_iso.push_back(i % (c / iso) == 0);
  return is_iso;
}

// `cells` rounded up to a multiple of `iso` (unchanged when iso is 0).
int multiple_of(int cells, int iso) {
  return iso > 0 ? (cells + iso - 1) / iso * iso : cells;
}

// The soup's point pairs along iso-parameter lines as edges of the welded
// mesh, each once. A point's vertex is the weld's; where a vertex was split
// (fans meeting at a point), the edge is looked for among the vertices at
// the same place.
EdgeList iso_edges(const Polyhedron& mesh, const EdgeList& lines,
                   const std::vector<int>& vertex_of_point) {
  std::map<std::array<double, 3>, std::vector<int>> at_place;  // built when first needed
  auto place = [&](int v) {
    const auto p = mesh.point(Polyhedron::VertexHandle(v));
    return std::array<double, 3>{p[0], p[1], p[2]};
  };
  auto edge_between = [&](int a, int b) {
    auto h = mesh.find_halfedge(Polyhedron::VertexHandle(a), Polyhedron::VertexHandle(b));
    if (h.is_valid()) return h;
    if (at_place.empty())
      for (auto v : mesh.vertices()) at_place[place(v.idx())].push_back(v.idx());
    for (int x : at_place[place(a)])
      for (int y : at_place[place(b)]) {
        h = mesh.find_halfedge(Polyhedron::VertexHandle(x), Polyhedron::VertexHandle(y));
        if (h.is_valid()) return h;
      }
    return h;
  };
  std::vector<char> taken(mesh.n_edges(), 0);
  EdgeList out;
  for (const auto& [s, t] : lines) {
    const int a = vertex_of_point[s], b = vertex_of_point[t];
    if (a < 0 || b < 0 || a == b) continue;  // a collapsed cell side (a pole)
    const auto h = edge_between(a, b);
    if (!h.is_valid()) continue;
    const auto e = mesh.edge_handle(h);
    if (taken[e.idx()]) continue;
    taken[e.idx()] = 1;
    out.push_back({mesh.from_vertex_handle(h).idx(), mesh.to_vertex_handle(h).idx()});
  }
  return out;
}

std::vector<double> uniform(double a, double b, int cells) {
  std::vector<double> t(cells + 1);
  for (int i = 0; i <= cells; ++i) t[i] = i == cells ? b : a + (b - a) * i / cells;
  return t;
}

// Step 3 for one grid of a surface given by `eval` (point and normal).
// `lines` gets the point pairs along the grid's iso-parameter lines.
void emit(const Grid& grid,
          const std::function<void(double, double, glm::dvec3&, glm::dvec3&)>& eval, int group,
          bool triangles, FaceSoup& soup, EdgeList& lines, int& samples) {
  const int nu = static_cast<int>(grid.us.size()), nv = static_cast<int>(grid.vs.size());
  const int base = static_cast<int>(soup.points.size());
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j < nv; ++j) {
      glm::dvec3 p, n;
      eval(grid.us[i], grid.vs[j], p, n);
      soup.points.push_back(p);
      soup.normals.push_back(n);
      ++samples;
    }
  }
  auto at = [&](int i, int j) { return base + i * nv + j; };
  for (int i = 0; i < static_cast<int>(grid.iso_us.size()); ++i)
    if (grid.iso_us[i])
      for (int j = 0; j + 1 < nv; ++j) lines.push_back({at(i, j), at(i, j + 1)});
  for (int j = 0; j < static_cast<int>(grid.iso_vs.size()); ++j)
    if (grid.iso_vs[j])
      for (int i = 0; i + 1 < nu; ++i) lines.push_back({at(i, j), at(i + 1, j)});
  for (int i = 0; i + 1 < nu; ++i) {
    for (int j = 0; j + 1 < nv; ++j) {
      // (u_i, v_j) -> (u_i+1, v_j) -> (u_i+1, v_j+1) -> (u_i, v_j+1) turns
      // counter-clockwise about S_u x S_v.
      const int a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      if (!triangles) {
        soup.faces.add({a, b, c, d});
        soup.groups.push_back(group);
        continue;
      }
      const double ac = glm::length(soup.points[a] - soup.points[c]);
      const double bd = glm::length(soup.points[b] - soup.points[d]);
      if (ac <= bd) {
        soup.faces.add({a, b, c});
        soup.faces.add({a, c, d});
      } else {
        soup.faces.add({a, b, d});
        soup.faces.add({b, c, d});
      }
      soup.groups.push_back(group);
      soup.groups.push_back(group);
    }
  }
}

// The largest angle in degrees between normals of grid neighbours along u
// (along_u) or along v.
enum class Along { u, v };

double max_normal_angle(const Grid& grid,
                        const std::function<void(double, double, glm::dvec3&, glm::dvec3&)>& eval,
                        Along direction) {
  const bool along_u = direction == Along::u;
  std::vector<glm::dvec3> normals;
  for (double u : grid.us) {
    for (double v : grid.vs) {
      glm::dvec3 p, n;
      eval(u, v, p, n);
      normals.push_back(n);
    }
  }
  const int nv = static_cast<int>(grid.vs.size());
  double worst = 0.0;
  for (int i = 0; i < static_cast<int>(grid.us.size()); ++i) {
    for (int j = 0; j < nv; ++j) {
      const int i2 = along_u ? i + 1 : i, j2 = along_u ? j : j + 1;
      if (i2 >= static_cast<int>(grid.us.size()) || j2 >= nv) continue;
      const glm::dvec3 a = normals[i * nv + j], b = normals[i2 * nv + j2];
      if (a == glm::dvec3(0.0) || b == glm::dvec3(0.0)) continue;
      worst = std::max(worst, std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0)) * 180.0 / M_PI);
    }
  }
  return worst;
}

// The cells that bring a measured normal angle down to the largest allowed.
int refine(int cells, double angle, double max_angle) {
  if (angle <= max_angle) return cells;
  const double wanted = std::ceil(cells * angle / max_angle * 1.1);
  return static_cast<int>(std::clamp(wanted, cells + 1.0, static_cast<double>(kMaxCells)));
}

// Throws core::InputError when `cells` quads (split or not) exceed the limit.
void check_size(double cells, const TessellationOptions& options) {
  const double faces = options.triangles ? 2.0 * cells : cells;
  if (faces <= static_cast<double>(options.max_faces)) return;
  char buffer[160];
  std::snprintf(buffer, sizeof buffer,
                "the tessellation would make %.0f faces (about %.1f GiB); the limit is %zu faces: "
                "use a coarser grid or a larger tolerance",
                faces, faces * 400.0 / (1 << 30), options.max_faces);
  throw core::InputError(buffer);
}

// Throws core::InputError for iso-parameter counts out of range.
void check_iso(const TessellationOptions& options) {
  for (int iso : {options.iso_u, options.iso_v})
    if (iso < 0 || iso > kMaxIsoCells)
      throw core::InputError("iso-parameter cells " + std::to_string(iso) +
                             " per patch: expected 0 (none) to " + std::to_string(kMaxIsoCells));
}

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) { return parent[x] == x ? x : parent[x] = find(parent[x]); }
  void join(int a, int b) { parent[find(a)] = find(b); }
};

// A boundary row of control points as a key independent of its direction.
std::vector<std::array<long long, 3>> boundary_key(std::vector<glm::dvec3> row, double scale) {
  std::vector<std::array<long long, 3>> key;
  for (const auto& p : row) {
    key.push_back(
        {std::llround(p.x / scale), std::llround(p.y / scale), std::llround(p.z / scale)});
  }
  auto reversed = key;
  std::reverse(reversed.begin(), reversed.end());
  return std::min(key, reversed);
}

// Step 4: the soup welded, and its iso-parameter lines found in the mesh.
Polyhedron welded(FaceSoup soup, const EdgeList& lines, TessellationReport& r) {
  WeldOptions options;
  options.map_points = !lines.empty();
  Polyhedron mesh = weld(std::move(soup), options, &r.weld);
  if (!lines.empty()) r.iso_edges = iso_edges(mesh, lines, r.weld.vertex_of_point);
  r.weld.vertex_of_point = {};
  return mesh;
}

// Step 2: patches that share a boundary get the same count along it, the
// largest of them, rounded up to a multiple of every iso count along it.
// Boundaries v = 0, v = n run along u; u = 0, u = m along v. `cells` holds
// [2p] along u and [2p+1] along v.
void share_boundary_counts(std::span<const curves::BezierPatch> patches,
                           const TessellationOptions& options, std::vector<int>& cells) {
  const int count = static_cast<int>(patches.size());
  glm::dvec3 lo(INFINITY), hi(-INFINITY);
  for (const auto& patch : patches) {
    for (const auto& q : patch.points()) lo = glm::min(lo, q), hi = glm::max(hi, q);
  }
  const double scale = std::max(1e-9 * glm::length(hi - lo), 1e-300);
  UnionFind classes(2 * count);
  std::map<std::vector<std::array<long long, 3>>, int> seen;
  for (int p = 0; p < count; ++p) {
    const auto& patch = patches[p];
    const int m = patch.degree_u(), n = patch.degree_v();
    std::vector<glm::dvec3> rows[4];
    for (int i = 0; i <= m; ++i)
      rows[0].push_back(patch.point(i, 0)), rows[1].push_back(patch.point(i, n));
    for (int j = 0; j <= n; ++j)
      rows[2].push_back(patch.point(0, j)), rows[3].push_back(patch.point(m, j));
    for (int side = 0; side < 4; ++side) {
      const auto key = boundary_key(rows[side], scale);
      if (std::all_of(key.begin(), key.end(), [&](const auto& k) { return k == key[0]; })) continue;
      const int node = 2 * p + (side < 2 ? 0 : 1);
      const auto [it, inserted] = seen.emplace(key, node);
      if (!inserted) classes.join(node, it->second);
    }
  }
  // The largest count of each class, a multiple of every iso count in it.
  std::vector<int> largest(2 * count, 0), step(2 * count, 1);
  for (int node = 0; node < 2 * count; ++node) {
    const int root = classes.find(node);
    largest[root] = std::max(largest[root], cells[node]);
    const int iso = node % 2 == 0 ? options.iso_u : options.iso_v;
    if (iso > 0) step[root] = std::lcm(step[root], iso);
  }
  for (int node = 0; node < 2 * count; ++node) {
    const int root = classes.find(node);
    cells[node] = multiple_of(largest[root], step[root]);
  }
}

}  // namespace

double surface_tolerance(const ImageTolerance& image, std::span<const glm::dvec3> points) {
  double pixel = image.pixel;
  if (image.pixel_per_depth > 0.0) {
    double depth = INFINITY;
    for (const glm::dvec3& p : points)
      depth = std::min(depth, glm::dot(glm::dvec3(image.to_world * glm::dvec4(p, 1.0)) - image.eye,
                                       image.forward));
    pixel = image.pixel_per_depth * std::max(depth, image.near);
  }
  // The largest stretch of the placement, bounded by the Frobenius norm of
  // its linear part.
  const glm::dmat3 linear(image.to_world);
  double stretch = 0.0;
  for (int c = 0; c < 3; ++c) stretch += glm::dot(linear[c], linear[c]);
  return 0.5 * image.pixels * pixel / std::sqrt(std::max(stretch, 1e-300));
}

std::pair<int, int> cells_for_tolerance(const curves::BezierPatch& patch, double tolerance) {
  const int m = patch.degree_u(), n = patch.degree_v();
  double muu = 0.0, mvv = 0.0, muv = 0.0;
  for (int i = 0; i <= m; ++i) {
    for (int j = 0; j <= n; ++j) {
      if (i + 2 <= m) {
        muu = std::max(muu, glm::length(patch.point(i + 2, j) - 2.0 * patch.point(i + 1, j) +
                                        patch.point(i, j)));
      }
      if (j + 2 <= n) {
        mvv = std::max(mvv, glm::length(patch.point(i, j + 2) - 2.0 * patch.point(i, j + 1) +
                                        patch.point(i, j)));
      }
      if (i + 1 <= m && j + 1 <= n) {
        muv = std::max(muv, glm::length(patch.point(i + 1, j + 1) - patch.point(i + 1, j) -
                                        patch.point(i, j + 1) + patch.point(i, j)));
      }
    }
  }
  muu *= m * (m - 1);
  mvv *= n * (n - 1);
  muv *= m * n;
  auto cells = [&](double second) {
    const double c = std::ceil(std::sqrt(second / (4.0 * tolerance)));
    return static_cast<int>(std::clamp(c, 1.0, static_cast<double>(kMaxCells)));
  };
  return {cells(muu + muv), cells(mvv + muv)};
}

Polyhedron tessellate(std::span<const curves::BezierPatch> patches,
                      const TessellationOptions& options, TessellationReport* report) {
  TessellationReport local;
  TessellationReport& r = report ? *report : local;
  r = {};
  check_iso(options);
  const int count = static_cast<int>(patches.size());
  std::vector<int> cells(2 * count);  // [2p] along u, [2p+1] along v
  auto evaluator = [&](const curves::BezierPatch& patch) {
    return [&patch](double u, double v, glm::dvec3& p, glm::dvec3& n) {
      const auto d = patch.derivatives(u, v);
      p = d.point;
      n = curves::unit_normal(d);
      if (n == glm::dvec3(0.0)) n = patch.normal(u, v);  // a degenerate point
    };
  };
  // Step 1.
  const bool adaptive = options.tolerance > 0.0 || options.image.pixels > 0.0;
  for (int p = 0; p < count; ++p) {
    if (!adaptive) {
      cells[2 * p] = multiple_of(std::clamp(options.grid_u, 1, kMaxCells), options.iso_u);
      cells[2 * p + 1] = multiple_of(std::clamp(options.grid_v, 1, kMaxCells), options.iso_v);
      continue;
    }
    const double tolerance = options.image.pixels > 0.0
                                 ? surface_tolerance(options.image, patches[p].points())
                                 : options.tolerance;
    if (!(tolerance > 0.0) || !std::isfinite(tolerance))
      throw core::InputError("patch " + std::to_string(p) + ": the chordal tolerance " +
                             core::format_number(tolerance) + " is not positive and finite");
    auto [nu, nv] = cells_for_tolerance(patches[p], tolerance);
    const auto eval = evaluator(patches[p]);
    // The normal turns about in proportion to the arc between samples, so a
    // measured angle a at n cells asks for about n a / max_angle cells.
    for (int round = 0; round < 4; ++round) {
      const Grid grid{uniform(0, 1, nu), uniform(0, 1, nv), {}, {}};
      const double au = max_normal_angle(grid, eval, Along::u);
      const double av = max_normal_angle(grid, eval, Along::v);
      if (au <= options.max_angle && av <= options.max_angle) break;
      nu = refine(nu, au, options.max_angle);
      nv = refine(nv, av, options.max_angle);
    }
    cells[2 * p] = nu;
    cells[2 * p + 1] = nv;
  }
  // Step 2.
  if (adaptive) share_boundary_counts(patches, options, cells);
  // Step 3.
  double total = 0.0;
  for (int p = 0; p < count; ++p) total += static_cast<double>(cells[2 * p]) * cells[2 * p + 1];
  check_size(total, options);
  FaceSoup soup;
  EdgeList lines;
  core::ProgressTask progress("tessellation", total);
  for (int p = 0; p < count; ++p) {
    const int cu = cells[2 * p], cv = cells[2 * p + 1];
    r.cells.push_back({cu, cv});
    const Grid grid{uniform(0, 1, cu), uniform(0, 1, cv), iso_lines({cu}, options.iso_u),
                    iso_lines({cv}, options.iso_v)};
    emit(grid, evaluator(patches[p]), p, options.triangles, soup, lines, r.samples);
    progress.advance(static_cast<double>(cu) * cv);
  }
  // Step 4.
  return welded(std::move(soup), lines, r);
}

Polyhedron tessellate(const curves::BSplineSurface& surface, const TessellationOptions& options,
                      TessellationReport* report) {
  TessellationReport local;
  TessellationReport& r = report ? *report : local;
  r = {};
  check_iso(options);
  const double tolerance = options.image.pixels > 0.0
                               ? surface_tolerance(options.image, surface.points())
                               : options.tolerance;
  if (options.image.pixels > 0.0 && !(tolerance > 0.0 && std::isfinite(tolerance)))
    throw core::InputError("the chordal tolerance " + core::format_number(tolerance) +
                           " is not positive and finite");
  const auto eval = [&surface](double u, double v, glm::dvec3& p, glm::dvec3& n) {
    const auto d = surface.derivatives(u, v);
    p = d.point;
    n = curves::unit_normal(d);
    if (n == glm::dvec3(0.0)) n = surface.normal(u, v);  // a pole
  };
  // The distinct knots of each domain: every knot span gets its own cells.
  auto spans = [](const curves::KnotVector& knots) {
    const auto [a, b] = knots.domain();
    std::vector<double> breaks;
    for (double k : knots.knots()) {
      if (k >= a && k <= b && (breaks.empty() || breaks.back() != k)) breaks.push_back(k);
    }
    return breaks;
  };
  const auto bu = spans(surface.knots_u()), bv = spans(surface.knots_v());
  std::vector<int> cu(bu.size() - 1, std::clamp(options.grid_u, 1, kMaxCells));
  std::vector<int> cv(bv.size() - 1, std::clamp(options.grid_v, 1, kMaxCells));
  auto check_grid = [&] {
    const double su = std::accumulate(cu.begin(), cu.end(), 0.0);
    const double sv = std::accumulate(cv.begin(), cv.end(), 0.0);
    check_size(su * sv, options);
  };
  check_grid();
  auto lines = [](const std::vector<double>& breaks, const std::vector<int>& cells) {
    std::vector<double> t;
    for (std::size_t s = 0; s + 1 < breaks.size(); ++s) {
      const auto piece = uniform(breaks[s], breaks[s + 1], cells[s]);
      t.insert(t.end(), piece.begin() + (s == 0 ? 0 : 1), piece.end());
    }
    return t;
  };
  if (tolerance > 0.0) {
    // Estimate each span column's and row's second differences from samples
    // (the span's polynomial is not at hand as a control net), then refine by
    // the normal angle. Columns (rows) of spans share their counts, so the
    // grid is one crack-free lattice.
    auto estimate = [&](bool along_u) {
      const auto& breaks = along_u ? bu : bv;
      const auto& other = along_u ? bv : bu;
      std::vector<int> result(breaks.size() - 1, 1);
      for (std::size_t s = 0; s + 1 < breaks.size(); ++s) {
        double second = 0.0;
        const int k = 8;
        const double h = (breaks[s + 1] - breaks[s]) / k;
        for (std::size_t o = 0; o + 1 < other.size(); ++o) {
          for (int q = 0; q <= 4; ++q) {
            const double w = other[o] + (other[o + 1] - other[o]) * q / 4.0;
            for (int i = 0; i + 2 <= k; ++i) {
              const double t = breaks[s] + i * h;
              auto at = [&](double x) {
                return along_u ? surface.evaluate(x, w) : surface.evaluate(w, x);
              };
              second =
                  std::max(second, glm::length(at(t + 2 * h) - 2.0 * at(t + h) + at(t)) / (h * h));
              r.samples += 3;
            }
          }
        }
        // Chord error of a cell of width H is about second * H^2 / 8; with a
        // margin of 2 for the sampled estimate.
        const double width = breaks[s + 1] - breaks[s];
        const double cells = std::ceil(width * std::sqrt(2.0 * second / (8.0 * tolerance)));
        result[s] = static_cast<int>(std::clamp(cells, 1.0, static_cast<double>(kMaxCells)));
      }
      return result;
    };
    cu = estimate(true);
    cv = estimate(false);
    // Then measure: the surface at the centre and edge midpoints of each cell
    // against its bilinear facet, and the normal angle between neighbours;
    // refine the span columns (rows) that miss either.
    for (int round = 0; round < 6; ++round) {
      bool changed = false;
      for (int direction = 0; direction < 2; ++direction) {
        const bool along_u = direction == 0;
        auto& counts = along_u ? cu : cv;
        const auto& breaks = along_u ? bu : bv;
        const auto other = lines(along_u ? bv : bu, along_u ? cv : cu);
        for (std::size_t s = 0; s + 1 < breaks.size(); ++s) {
          const auto mine = uniform(breaks[s], breaks[s + 1], counts[s]);
          double error = 0.0, angle = 0.0;
          for (std::size_t i = 0; i + 1 < mine.size(); ++i) {
            for (std::size_t j = 0; j + 1 < other.size(); ++j) {
              auto at = [&](double a, double b) {
                return along_u ? surface.evaluate(a, b) : surface.evaluate(b, a);
              };
              auto normal_at = [&](double a, double b) {
                return along_u ? surface.normal(a, b) : surface.normal(b, a);
              };
              const double a0 = mine[i], a1 = mine[i + 1], b0 = other[j], b1 = other[j + 1];
              const glm::dvec3 p00 = at(a0, b0), p10 = at(a1, b0), p01 = at(a0, b1),
                               p11 = at(a1, b1);
              const glm::dvec3 centre = at(0.5 * (a0 + a1), 0.5 * (b0 + b1));
              const glm::dvec3 mid = at(0.5 * (a0 + a1), b0);
              error = std::max({error, glm::length(centre - 0.25 * (p00 + p10 + p01 + p11)),
                                glm::length(mid - 0.5 * (p00 + p10))});
              const glm::dvec3 n0 = normal_at(a0, b0), n1 = normal_at(a1, b0);
              if (n0 != glm::dvec3(0.0) && n1 != glm::dvec3(0.0)) {
                angle = std::max(angle,
                                 std::acos(std::clamp(glm::dot(n0, n1), -1.0, 1.0)) * 180.0 / M_PI);
              }
              r.samples += 8;
            }
          }
          int wanted = counts[s];
          if (error > tolerance) {
            // Chord error falls with the square of the cell width.
            wanted = std::max(
                wanted,
                static_cast<int>(std::ceil(counts[s] * std::sqrt(error / tolerance) * 1.1)));
          }
          wanted = std::max(wanted, refine(counts[s], angle, options.max_angle));
          wanted = std::min(wanted, kMaxCells);
          if (wanted != counts[s]) {
            counts[s] = wanted;
            changed = true;
          }
        }
      }
      if (!changed) break;
      check_grid();
    }
  }
  for (int& c : cu) c = multiple_of(c, options.iso_u);
  for (int& c : cv) c = multiple_of(c, options.iso_v);
  r.grid_u = lines(bu, cu);
  r.grid_v = lines(bv, cv);
  check_size(static_cast<double>(r.grid_u.size() - 1) * (r.grid_v.size() - 1), options);
  FaceSoup soup;
  EdgeList iso;
  emit(Grid{r.grid_u, r.grid_v, iso_lines(cu, options.iso_u), iso_lines(cv, options.iso_v)}, eval,
       0, options.triangles, soup, iso, r.samples);
  return welded(std::move(soup), iso, r);
}

}  // namespace sightline::meshing
