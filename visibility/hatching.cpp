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
#include <span>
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

// Step 1: the tones at the corners of a triangle, and its corners in the world.
struct CornerTones {
  std::array<glm::dvec3, 3> world;
  std::array<double, 3> tone;
};

CornerTones corner_tones(const meshing::Polyhedron& mesh, const ProjectedScene& scene,
                         const ProjectedTriangle& t, const VertexLight& light,
                         std::span<const Light> lights, const Material& m,
                         const glm::dvec3& ambient) {
  const View& view = scene.view;
  const bool behind = scene.facing[t.face] == Facing::back;
  CornerTones out;
  glm::dvec3 face_n(0.0);
  for (int i = 0; i < 3; ++i) {
    out.world[i] = view.to_world(view.from_image(t.p[i]));
    glm::dvec3 l;
    if (t.vertex[i] >= 0) {
      l = behind ? light.back[t.vertex[i]] : light.front[t.vertex[i]];
    } else {  // a point made on the near plane: lit with the face's normal
      if (face_n == glm::dvec3(0.0)) {
        face_n = glm::normalize(face_normal(mesh, mesh.face_handle(t.face)));
        if (behind) face_n = -face_n;
      }
      l = diffuse_light(out.world[i], face_n, lights);
    }
    out.tone[i] = luminance(ambient * m.k_a + m.k_d * l);
  }
  return out;
}

// Step 2: the triangle's image cut by `level` (Sutherland-Hodgman, one
// plane): the convex region darker than it, into `region`. Each cut point is
// interpolated in the world from its edge's canonical end (the smaller
// vertex, or the smaller point), so both triangles of an edge cut it at one
// point.
void region_below(const View& view, const ProjectedTriangle& t, const CornerTones& c, double level,
                  std::vector<glm::dvec2>& region) {
  region.clear();
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    const bool in_i = c.tone[i] < level, in_j = c.tone[j] < level;
    if (in_i) region.push_back(glm::dvec2(t.p[i]));
    if (in_i == in_j) continue;
    const glm::dvec3 &wi = c.world[i], &wj = c.world[j];
    const bool from_i = t.vertex[i] >= 0 && t.vertex[j] >= 0
                            ? t.vertex[i] < t.vertex[j]
                            : std::tie(wi.x, wi.y, wi.z) < std::tie(wj.x, wj.y, wj.z);
    const int a = from_i ? i : j, b = from_i ? j : i;
    const double s = (level - c.tone[a]) / (c.tone[b] - c.tone[a]);
    const glm::dvec3 cut = c.world[a] + s * (c.world[b] - c.world[a]);
    region.push_back(glm::dvec2(view.to_image(view.to_view(cut))));
  }
}

// A family of lattice lines: their direction and unit normal in the image.
struct Family {
  glm::dvec2 along, across;
  double level;
};

// Step 3: the family's lattice lines across the convex region, each clipped
// to it and its ends lifted onto the triangle's plane, appended to `out`.
void lattice_strokes(const View& view, const ProjectedTriangle& t,
                     std::span<const glm::dvec2> region, const Family& f, double spacing, int layer,
                     std::vector<WorldSegment>& out) {
  double lo = INFINITY, hi = -INFINITY;
  for (const glm::dvec2& q : region) {
    lo = std::min(lo, glm::dot(q, f.across));
    hi = std::max(hi, glm::dot(q, f.across));
  }
  auto lifted = [&](const glm::dvec2& q) {
    return view.to_world(view.from_image({q.x, q.y, t.depth_at(q)}));
  };
  const double first = std::ceil(lo / spacing), last = std::floor(hi / spacing);
  for (double line = first; line <= last; ++line) {
    const double c = line * spacing;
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
    WorldSegment s;
    s.a = lifted(qa);
    s.b = lifted(qb);
    s.kind = EdgeKind::hatch;
    s.face0 = t.face;
    s.layer = layer;
    out.push_back(s);
  }
}

}  // namespace

std::vector<WorldSegment> hatch_lines(const World& world, const ProjectedScene& scene,
                                      const HatchOptions& options, int first_layer) {
  check(options);
  std::vector<WorldSegment> out;
  if (!world.mesh || options.levels.empty()) return out;
  const meshing::Polyhedron& mesh = *world.mesh;
  const std::vector<Light> lights =
      options.shading.lights.empty() ? default_lights(scene.view) : options.shading.lights;
  const std::vector<MaterialRange> materials = material_ranges(world);
  const VertexLight light = vertex_light(mesh, lights);
  const double highest = *std::max_element(options.levels.begin(), options.levels.end());
  std::vector<Family> families;
  for (std::size_t k = 0; k < options.angles.size(); ++k) {
    const double a = glm::radians(options.angles[k]);
    families.push_back(
        {{std::cos(a), -std::sin(a)}, {std::sin(a), std::cos(a)}, options.levels[k]});
  }
  std::vector<glm::dvec2> region;
  for (const ProjectedTriangle& t : scene.triangles) {
    if (scene.facing[t.face] == Facing::edge_on) continue;
    const CornerTones c = corner_tones(
        mesh, scene, t, light, lights,
        material_of_face(materials, t.face, options.shading.material), options.shading.ambient);
    const double darkest = std::min({c.tone[0], c.tone[1], c.tone[2]});
    if (!(darkest < highest)) continue;
    for (std::size_t k = 0; k < families.size(); ++k) {
      if (!(darkest < families[k].level)) continue;
      region_below(scene.view, t, c, families[k].level, region);
      if (region.size() < 3) continue;
      lattice_strokes(scene.view, t, region, families[k], options.spacing,
                      first_layer + static_cast<int>(k), out);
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
