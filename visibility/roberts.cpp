// Roberts' algorithm for scenes of convex polyhedra.
//
// L. G. Roberts, "Machine perception of three-dimensional solids", MIT Lincoln
// Laboratory TR 315, 1963; in the formulation of Rogers, "Procedural Elements
// for Computer Graphics", 2nd ed., section 4-3.
//
// Every solid is the intersection of the half-spaces of its face planes, taken
// in the perspective-normalized space where the view is a parallel projection
// along +depth (so a perspective view is handled by the same test).
//  1. Phase 1: the edges whose faces all turn away are removed (edge
//     selection never offers them).
//  2. Phase 2: for each remaining edge P(t) = a + t (b - a) and each solid
//     (its own too: a silhouette edge seen edge-on can lie behind its own
//     front face) whose image extent overlaps the edge's and which reaches nearer
//     than the edge's far end, the points Q = P(t) - alpha e_depth, alpha > 0,
//     on the ray toward the eye, lie in the solid where every plane gives
//     h_j(t, alpha) = plane_j . (Q, 1) <= 0. That is a linear program in
//     (t, alpha); the t-range of its feasible polygon is the part the solid
//     hides, one interval because the solid is convex.
//  3. The visible parts are what no solid hides.
#include "visibility/roberts.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>

#include "core/input_error.h"
#include "meshing/mesh_stats.h"
#include "meshing/plane_equation.h"

namespace sightline::visibility {

namespace {

using meshing::Polyhedron;

struct WorldPlane {
  glm::dvec3 n;
  double d;  // n . x + d
  double evaluate(const glm::dvec3& p) const { return glm::dot(n, p) + d; }
};

// The face's unit plane; `area2` receives |Newell normal| (twice the area).
WorldPlane face_plane(const Polyhedron& mesh, Polyhedron::FaceHandle f, double* area2 = nullptr) {
  std::vector<glm::dvec3> polygon;
  for (auto v : mesh.fv_range(f)) polygon.push_back(meshing::to_glm(mesh.point(v)));
  const auto plane = meshing::newell_plane(polygon);
  const double length = glm::length(plane.normal());
  if (area2) *area2 = length;
  if (!(length > 0.0)) return {{0, 0, 0}, 0};
  return {plane.normal() / length, plane.d / length};
}

[[noreturn]] void refuse(int component, int components, int first_face, int faces,
                         const std::string& why) {
  throw core::InputError(
      "mesh component " + std::to_string(component + 1) + " of " + std::to_string(components) +
      " (face " + std::to_string(first_face) + " and " + std::to_string(faces - 1) +
      " more) is not convex: " + why +
      "; Roberts' algorithm needs convex solids, use --algorithm appel for this mesh");
}

// Clips the convex polygon in the (t, alpha) plane to u + v t + w alpha <= 0.
void clip(std::vector<glm::dvec2>& polygon, double u, double v, double w,
          std::vector<glm::dvec2>& scratch) {
  scratch.clear();
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec2& p = polygon[i];
    const glm::dvec2& q = polygon[(i + 1) % n];
    const double fp = u + v * p.x + w * p.y, fq = u + v * q.x + w * q.y;
    if (fp <= 0.0) scratch.push_back(p);
    if ((fp <= 0.0) != (fq <= 0.0)) scratch.push_back(p + (fp / (fp - fq)) * (q - p));
  }
  polygon.swap(scratch);
}

}  // namespace

std::vector<ConvexSolid> convex_solids(const Polyhedron& mesh, const View& view) {
  int count = 0;
  const std::vector<int> component = meshing::face_components(mesh, &count);
  std::vector<std::vector<Polyhedron::FaceHandle>> faces(count);
  for (auto f : mesh.faces()) faces[component[f.idx()]].push_back(f);

  // World planes to normalized-space planes: plane' = plane M^-1, M taking
  // world points to homogeneous normalized ones; signs hold in front of the eye.
  const glm::dmat4 m = view.normalizing * view.world_to_view;
  const glm::dmat4 to_normalized = glm::transpose(glm::inverse(m));
  const glm::dvec4 near_plane =
      glm::transpose(glm::inverse(view.normalizing)) * glm::dvec4(0.0, 0.0, 1.0, view.near);

  std::vector<ConvexSolid> solids;
  for (int c = 0; c < count; ++c) {
    const auto& fs = faces[c];
    const int first = fs.front().idx(), n_faces = static_cast<int>(fs.size());
    // The component's vertices and its boundary.
    std::vector<glm::dvec3> points;
    std::vector<OpenMesh::SmartHalfedgeHandle> boundary;
    {
      std::vector<char> seen(mesh.n_vertices(), 0);
      for (auto f : fs)
        for (auto h : mesh.fh_range(f)) {
          if (!seen[h.from().idx()]) {
            seen[h.from().idx()] = 1;
            points.push_back(meshing::to_glm(mesh.point(h.from())));
          }
          if (h.opp().is_boundary()) boundary.push_back(h);
        }
    }
    glm::dvec3 lo(1e300), hi(-1e300), centroid(0.0);
    for (const auto& p : points) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
      centroid += p;
    }
    centroid /= double(points.size());
    const double tol = 1e-9 * std::max(glm::length(hi - lo), 1e-300);

    std::vector<WorldPlane> planes;
    bool flat = false;
    if (boundary.empty()) {
      // A closed solid: every vertex inside every face plane (all of them
      // for small solids, the neighbours' and a spread sample for large ones).
      int euler = 0;
      {
        int edges = 0;
        for (auto f : fs) edges += static_cast<int>(mesh.valence(f));
        euler = static_cast<int>(points.size()) - edges / 2 + n_faces;
      }
      if (euler != 2) refuse(c, count, first, n_faces, "it is not a sphere-like closed surface");
      const std::size_t step = std::max<std::size_t>(1, points.size() * fs.size() / 20000000);
      for (auto f : fs) {
        const WorldPlane p = face_plane(mesh, f);
        if (p.n == glm::dvec3(0.0)) continue;
        for (auto h : mesh.fh_range(f))
          for (auto v : mesh.fv_range(h.opp().face()))
            if (p.evaluate(meshing::to_glm(mesh.point(v))) > tol)
              refuse(c, count, first, n_faces,
                     "the faces " + std::to_string(f.idx()) + " and " +
                         std::to_string(h.opp().face().idx()) + " fold inward");
        for (std::size_t i = f.idx() % step; i < points.size(); i += step)
          if (p.evaluate(points[i]) > tol)
            refuse(c, count, first, n_faces,
                   "a vertex lies outside the plane of face " + std::to_string(f.idx()));
        planes.push_back(p);
      }
    } else {
      // An open component must be one flat convex polygon.
      WorldPlane p{{0, 0, 0}, 0};
      double best = 0.0;
      for (auto f : fs) {  // the plane of the largest face
        double area2 = 0.0;
        const WorldPlane plane = face_plane(mesh, f, &area2);
        if (area2 > best) {
          best = area2;
          p = plane;
        }
      }
      for (const auto& q : points)
        if (std::abs(p.evaluate(q)) > tol)
          refuse(c, count, first, n_faces,
                 "it is open and not flat (an open component must be one flat convex polygon)");
      planes.push_back(p);
      for (auto h : boundary) {
        const glm::dvec3 a = meshing::to_glm(mesh.point(h.from()));
        const glm::dvec3 b = meshing::to_glm(mesh.point(h.to()));
        glm::dvec3 n = glm::cross(b - a, p.n);  // outward for a counter-clockwise boundary
        const double length = glm::length(n);
        if (!(length > 0.0)) continue;
        n /= length;
        const WorldPlane side{n, -glm::dot(n, a)};
        for (auto g : boundary)
          if (side.evaluate(meshing::to_glm(mesh.point(g.to()))) > tol)
            refuse(c, count, first, n_faces, "its outline is not convex");
        planes.push_back(side);
      }
      flat = true;
    }

    ConvexSolid solid;
    solid.flat = flat;
    solid.component = c;
    for (const auto& p : planes) solid.planes.push_back(to_normalized * glm::dvec4(p.n, p.d));
    if (!flat) solid.planes.push_back(near_plane);
    bool reaches_near = false;
    solid.min_depth = 1e300;
    for (const auto& p : points) {
      const glm::dvec3 v = view.to_view(p);
      if (View::distance(v) < view.near) {
        reaches_near = true;
        continue;
      }
      const glm::dvec3 q = view.to_image(v);
      solid.box.add({q.x, q.y});
      solid.min_depth = std::min(solid.min_depth, q.z);
    }
    if (reaches_near) {
      solid.box = Box2{};
      solid.min_depth = view.to_image(glm::dvec3(0.0, 0.0, -view.near)).z;
    }
    solids.push_back(std::move(solid));
  }
  return solids;
}

std::optional<std::pair<double, double>> hidden_by(const ConvexSolid& solid, const glm::dvec3& a,
                                                   const glm::dvec3& b) {
  const double alpha_min = ProjectedScene::depth_tolerance(std::max(std::abs(a.z), std::abs(b.z)));
  const glm::dvec3 d = b - a;
  if (solid.flat) {
    // The ray meets the polygon's plane at alpha(t) = plane(P(t)) / plane.z.
    const glm::dvec4& p0 = solid.planes[0];
    if (p0.z == 0.0) return std::nullopt;  // edge-on: hides nothing
    const double c0 = glm::dot(p0, glm::dvec4(a, 1.0)) / p0.z;
    const double k0 = glm::dot(p0, glm::dvec4(d, 0.0)) / p0.z;
    double lo = 0.0, hi = 1.0;
    auto keep = [&](double u, double v) {  // u + v t <= 0
      if (v == 0.0) {
        if (u > 0.0) hi = -1.0;
        return;
      }
      const double t = -u / v;
      if (v > 0.0)
        hi = std::min(hi, t);
      else
        lo = std::max(lo, t);
    };
    keep(alpha_min - c0, -k0);  // alpha(t) >= alpha_min
    for (std::size_t j = 1; j < solid.planes.size() && lo <= hi; ++j) {
      const glm::dvec4& p = solid.planes[j];
      // side_j(P(t) - alpha(t) e_depth) <= 0
      keep(glm::dot(p, glm::dvec4(a, 1.0)) - c0 * p.z, glm::dot(p, glm::dvec4(d, 0.0)) - k0 * p.z);
    }
    if (!(hi > lo)) return std::nullopt;
    return std::pair{lo, hi};
  }
  const double alpha_max = std::max(a.z, b.z) - solid.min_depth;
  if (!(alpha_max > alpha_min)) return std::nullopt;
  std::vector<glm::dvec2> polygon = {
      {0.0, alpha_min}, {1.0, alpha_min}, {1.0, alpha_max}, {0.0, alpha_max}};
  std::vector<glm::dvec2> scratch;
  for (const glm::dvec4& p : solid.planes) {
    clip(polygon, glm::dot(p, glm::dvec4(a, 1.0)), glm::dot(p, glm::dvec4(d, 0.0)), -p.z, scratch);
    if (polygon.size() < 3) return std::nullopt;
  }
  double lo = 1.0, hi = 0.0;
  for (const auto& q : polygon) {
    lo = std::min(lo, q.x);
    hi = std::max(hi, q.x);
  }
  if (!(hi > lo)) return std::nullopt;
  return std::pair{std::max(lo, 0.0), std::min(hi, 1.0)};
}

LineDrawing draw_roberts(const Polyhedron& mesh, const View& view, const HlrOptions& options) {
  return draw_roberts(borrow_world(mesh), view, options);
}

LineDrawing draw_roberts(const World& world, const View& view, const HlrOptions& options) {
  const Polyhedron& mesh = *world.mesh;
  const std::vector<ConvexSolid> solids = convex_solids(mesh, view);
  const auto facing = face_facing(mesh, view);
  // Phase 1: edge selection leaves out every edge whose faces all turn away.
  auto segments = world_lines(world, facing, options.edges);
  std::vector<std::string> layers = world.layers;
  if (options.hatch) {
    SceneOptions projection = with_components(world, options.scene);
    projection.line_queries = false;
    add_hatching(world, project_scene(mesh, view, projection), *options.hatch, segments, layers);
  }

  std::vector<Box2> boxes;
  std::vector<std::uint32_t> unbounded;
  for (std::size_t i = 0; i < solids.size(); ++i) {
    boxes.push_back(solids[i].box);
    if (solids[i].box.empty()) unbounded.push_back(static_cast<std::uint32_t>(i));
  }
  const ImageGrid grid(boxes, solids.size());

  LineDrawing drawing = trace_segments(view, segments, options.keep_hidden, [&] {
    auto stamp = std::make_shared<std::vector<std::uint32_t>>(solids.size(), 0);
    auto round = std::make_shared<std::uint32_t>(0);
    auto hidden = std::make_shared<std::vector<std::pair<double, double>>>();
    return SegmentVisibility(
        [&, stamp, round, hidden](const ProjectedSegment& s, std::vector<VisibilityRun>& runs) {
          // 2. Phase 2: the solids that can reach the edge.
          const double far = std::max(s.a.z, s.b.z);
          hidden->clear();
          ++*round;
          auto test = [&](std::uint32_t i) {
            if ((*stamp)[i] == *round) return;
            (*stamp)[i] = *round;
            const ConvexSolid& solid = solids[i];
            if (solid.min_depth >= far) return;
            if (auto h = hidden_by(solid, s.a, s.b)) hidden->push_back(*h);
          };
          for (std::uint32_t i : unbounded) test(i);
          grid.for_each_near_segment({s.a.x, s.a.y}, {s.b.x, s.b.y}, test);
          // 3. The visible parts are the complement of the union.
          std::sort(hidden->begin(), hidden->end());
          double t = 0.0;
          for (const auto& [lo, hi] : *hidden) {
            if (hi <= t) continue;
            if (lo > t) runs.push_back({t, lo, false});
            runs.push_back({std::max(lo, t), hi, true});
            t = hi;
          }
          if (t < 1.0) runs.push_back({t, 1.0, false});
        });
  });
  drawing.layers = std::move(layers);
  return drawing;
}

}  // namespace sightline::visibility
