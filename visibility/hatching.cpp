// Hatching: tone drawn with parallel lines (the pen plotter's answer to
// shading; the tone is the render pipeline's Gouraud intensity).
//   1. The light at every vertex, on the side each face shows (two-sided, as
//      shading does), and so the tone at each corner of each triangle.
//   2. For each triangle and each family whose level lies above the
//      triangle's darkest corner: the region below the level, the triangle
//      cut by the one line where the tone (linear over the triangle in the
//      world) equals the level; the cut points on its edges interpolated in
//      the world from each edge's canonical end and projected.
//   3. The family's lattice lines across the region (a convex polygon): each
//      clipped to it, its ends lifted back onto the triangle's plane.
// Visibility is the visible-line algorithm's: the strokes lie on their
// faces, which never hide them.
#include "visibility/hatching.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>

#include "core/input_error.h"
#include "visibility/render.h"

namespace sightline::visibility {

namespace {

double luminance(const glm::dvec3& c) {
  return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z;
}

// Step 1: the diffuse light at each vertex from the front and from behind.
struct VertexLight {
  std::vector<glm::dvec3> front, back;
};

VertexLight vertex_light(const meshing::Polyhedron& mesh, std::span<const Light> lights) {
  VertexLight out{std::vector<glm::dvec3>(mesh.n_vertices()),
                  std::vector<glm::dvec3>(mesh.n_vertices())};
  for (auto v : mesh.vertices()) {
    const glm::dvec3 n = shading_normal(mesh, v), p = meshing::to_glm(mesh.point(v));
    out.front[v.idx()] = diffuse_light(p, n, lights);
    out.back[v.idx()] = diffuse_light(p, -n, lights);
  }
  return out;
}

void check(const HatchOptions& o) {
  if (!(o.spacing > 0.0) || !std::isfinite(o.spacing))
    throw core::InputError("hatch: spacing " + core::format_number(o.spacing) +
                           ": must be a positive number of pixels");
  if (o.angles.size() != o.levels.size())
    throw core::InputError("hatch: " + std::to_string(o.angles.size()) + " angles and " +
                           std::to_string(o.levels.size()) +
                           " levels: give one level for each angle");
  for (double a : o.angles)
    if (!std::isfinite(a)) throw core::InputError("hatch: the angles must be finite");
  for (double l : o.levels)
    if (!std::isfinite(l)) throw core::InputError("hatch: the levels must be finite");
}

}  // namespace

std::vector<WorldSegment> hatch_lines(const World& world, const ProjectedScene& scene,
                                      const HatchOptions& options, int first_layer) {
  check(options);
  std::vector<WorldSegment> out;
  if (!world.mesh || options.levels.empty()) return out;
  const meshing::Polyhedron& mesh = *world.mesh;
  const View& view = scene.view;
  const std::vector<Light> lights =
      options.shading.lights.empty() ? default_lights(view) : options.shading.lights;
  const std::vector<MaterialRange> materials = material_ranges(world);
  const VertexLight light = vertex_light(mesh, lights);
  const double highest = *std::max_element(options.levels.begin(), options.levels.end());
  struct Family {
    glm::dvec2 along, across;  // the lines' direction and their unit normal
    double level;
  };
  std::vector<Family> families;
  for (std::size_t k = 0; k < options.angles.size(); ++k) {
    const double a = glm::radians(options.angles[k]);
    families.push_back(
        {{std::cos(a), -std::sin(a)}, {std::sin(a), std::cos(a)}, options.levels[k]});
  }
  std::vector<glm::dvec2> region;
  for (const ProjectedTriangle& t : scene.triangles) {
    if (scene.facing[t.face] == Facing::edge_on) continue;
    const bool behind = scene.facing[t.face] == Facing::back;
    const Material& m = material_of_face(materials, t.face, options.shading.material);
    // Step 1: the corners' tones.
    std::array<glm::dvec3, 3> w;
    std::array<double, 3> tone;
    glm::dvec3 face_n(0.0);
    for (int i = 0; i < 3; ++i) {
      w[i] = view.to_world(view.from_image(t.p[i]));
      glm::dvec3 l;
      if (t.vertex[i] >= 0) {
        l = behind ? light.back[t.vertex[i]] : light.front[t.vertex[i]];
      } else {  // a point made on the near plane: lit with the face's normal
        if (face_n == glm::dvec3(0.0)) {
          face_n = glm::normalize(face_normal(mesh, mesh.face_handle(t.face)));
          if (behind) face_n = -face_n;
        }
        l = diffuse_light(w[i], face_n, lights);
      }
      tone[i] = luminance(options.shading.ambient * m.k_a + m.k_d * l);
    }
    const double darkest = std::min({tone[0], tone[1], tone[2]});
    if (!(darkest < highest)) continue;
    for (std::size_t k = 0; k < families.size(); ++k) {
      const Family& f = families[k];
      if (!(darkest < f.level)) continue;
      // Step 2: the triangle cut by the level (Sutherland-Hodgman, one plane).
      region.clear();
      for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3;
        const bool in_i = tone[i] < f.level, in_j = tone[j] < f.level;
        if (in_i) region.push_back(glm::dvec2(t.p[i]));
        if (in_i == in_j) continue;
        // From the edge's canonical end (its smaller vertex, or its smaller
        // point), so that both triangles of the edge cut it at one point.
        const bool from_i =
            t.vertex[i] >= 0 && t.vertex[j] >= 0
                ? t.vertex[i] < t.vertex[j]
                : std::tie(w[i].x, w[i].y, w[i].z) < std::tie(w[j].x, w[j].y, w[j].z);
        const int a = from_i ? i : j, b = from_i ? j : i;
        const double s = (f.level - tone[a]) / (tone[b] - tone[a]);
        const glm::dvec3 cut = w[a] + s * (w[b] - w[a]);
        region.push_back(glm::dvec2(view.to_image(view.to_view(cut))));
      }
      if (region.size() < 3) continue;
      // Step 3: the lattice lines across the region.
      double lo = INFINITY, hi = -INFINITY;
      for (const glm::dvec2& q : region) {
        lo = std::min(lo, glm::dot(q, f.across));
        hi = std::max(hi, glm::dot(q, f.across));
      }
      const double first = std::ceil(lo / options.spacing), last = std::floor(hi / options.spacing);
      for (double line = first; line <= last; ++line) {
        const double c = line * options.spacing;
        double start = INFINITY, end = -INFINITY;
        glm::dvec2 qa(0.0), qb(0.0);
        for (std::size_t e = 0; e < region.size(); ++e) {
          const glm::dvec2 &p = region[e], &q = region[(e + 1) % region.size()];
          const double cp = glm::dot(p, f.across) - c, cq = glm::dot(q, f.across) - c;
          if ((cp > 0.0 && cq > 0.0) || (cp < 0.0 && cq < 0.0) || cp == cq) continue;
          const glm::dvec2 x = p + (cp / (cp - cq)) * (q - p);
          const double along = glm::dot(x, f.along);
          if (along < start) start = along, qa = x;
          if (along > end) end = along, qb = x;
        }
        if (!(end - start > 1e-9)) continue;
        auto lifted = [&](const glm::dvec2& q) {
          return view.to_world(view.from_image({q.x, q.y, t.depth_at(q)}));
        };
        WorldSegment s;
        s.a = lifted(qa);
        s.b = lifted(qb);
        s.kind = EdgeKind::hatch;
        s.face0 = t.face;
        s.layer = first_layer + static_cast<int>(k);
        out.push_back(s);
      }
      if (static_cast<double>(out.size()) > kMaxHatchPieces)
        throw core::InputError("hatch: more than " + core::format_number(kMaxHatchPieces) +
                               " pieces; use a larger spacing");
    }
  }
  return out;
}

void add_hatching(const World& world, const ProjectedScene& scene, const HatchOptions& options,
                  std::vector<WorldSegment>& lines, std::vector<std::string>& layers) {
  const auto strokes = hatch_lines(world, scene, options, static_cast<int>(layers.size()));
  for (std::size_t k = 0; k < options.levels.size(); ++k)
    layers.push_back("hatch-" + std::to_string(k + 1));
  lines.insert(lines.end(), strokes.begin(), strokes.end());
}

}  // namespace sightline::visibility
