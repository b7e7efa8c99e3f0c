// Ambient and diffuse illumination (Lambert; Foley, van Dam, Feiner, Hughes,
// "Computer Graphics", 16.1-16.2) with flat and Gouraud (1971) shading,
// applied to a visibility buffer (or the A-buffer's fragments) so that every
// solver is lit alike; shadows by shadow rays (Appel 1968; Whitted 1980)
// through a bounding volume hierarchy over the mesh.
//   1. The faces seen in the buffer: their unit normals, turned to the side
//      the eye sees, their colours (a ramp's, at the centroid) and (flat)
//      their light at their centroids.
//   2. Gouraud: the light and colour of the vertices seen, with the mesh's
//      vertex normals or the faces' around them.
//   3. Per pixel, the intensity of its triangle: the face's, or the corners'
//      interpolated with perspective-correct barycentric weights; with
//      shadows, each light's share only where its shadow ray is free.
#include "visibility/shading.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <iterator>
#include <numeric>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/big_vector.h"

#include "visibility/bvh.h"
#include "visibility/edge_selection.h"
#include "visibility/face_table.h"
#include "visibility/pixel_tiles.h"
#include "visibility/ray_casting.h"

namespace sightline::visibility {

namespace {

glm::dvec3 unit_or_zero(const glm::dvec3& v) {
  const double length = glm::length(v);
  return length > 0.0 && std::isfinite(length) ? v / length : glm::dvec3(0.0);
}

// The diffuse light at a surface point on the side of its unit normal
// (front) and on the other side (back): diffuse_light(point, normal, lights)
// and diffuse_light(point, -normal, lights), each light's direction and
// attenuation found once for both.
void diffuse_light_both_sides(const glm::dvec3& point, const glm::dvec3& normal,
                              std::span<const Light> lights, glm::dvec3& front, glm::dvec3& back) {
  front = back = glm::dvec3(0.0);
  for (const Light& light : lights) {
    glm::dvec3 to_light;
    double attenuation = 1.0;
    if (light.directional) {
      to_light = unit_or_zero(light.direction);
    } else {
      to_light = light.position - point;
      const double d = glm::length(to_light);
      to_light = unit_or_zero(to_light);
      const glm::dvec3& c = light.attenuation;
      attenuation = std::min(1.0, 1.0 / (c.x + c.y * d + c.z * d * d));
    }
    const double cosine = glm::dot(normal, to_light);
    if (cosine > 0.0) front += attenuation * cosine * light.intensity;
    if (-cosine > 0.0) back += attenuation * -cosine * light.intensity;
  }
}

}  // namespace

glm::dvec3 diffuse_light(const glm::dvec3& point, const glm::dvec3& normal,
                         std::span<const Light> lights) {
  glm::dvec3 front, back;
  diffuse_light_both_sides(point, normal, lights, front, back);
  return front;
}

glm::dvec3 shading_normal(const meshing::Polyhedron& mesh, meshing::Polyhedron::VertexHandle v) {
  glm::dvec3 n =
      mesh.has_vertex_normals() ? unit_or_zero(meshing::to_glm(mesh.normal(v))) : glm::dvec3(0.0);
  if (n != glm::dvec3(0.0)) return n;
  glm::dvec3 sum(0.0);
  for (auto f : mesh.vf_range(v)) sum += face_normal(mesh, f);
  return unit_or_zero(sum);
}

const Material& material_of_face(std::span<const MaterialRange> materials, int face,
                                 const Material& fallback) {
  const auto after =
      std::upper_bound(materials.begin(), materials.end(), static_cast<std::uint32_t>(face),
                       [](std::uint32_t f, const MaterialRange& r) { return f < r.first_face; });
  if (after != materials.begin() && std::prev(after)->material) return *std::prev(after)->material;
  return fallback;
}

glm::dvec3 illuminate(const glm::dvec3& point, const glm::dvec3& normal, const Material& material,
                      const ShadingOptions& options) {
  return options.ambient * material.k_a +
         material.k_d * diffuse_light(point, normal, options.lights);
}

namespace {

// Steps 1 and 2 for the triangles seen, and step 3 for any point of them.
class Shader {
 public:
  Shader(const meshing::Polyhedron& mesh, const ProjectedScene& scene,
         const ShadingOptions& options, std::span<const MaterialRange> materials,
         std::span<const std::int32_t> seen, ShadeReport* report)
      : mesh_(mesh),
        scene_(scene),
        view_(scene.view),
        options_(options),
        flat_(options.model == ShadingModel::flat),
        perspective_(scene.view.camera.projection == Projection::perspective),
        groups_(options.shadows ? static_cast<int>(options.lights.size()) : 1),
        horizon_(options.sky ? options.sky->horizon : options.background),
        faces_table_(scene.faces ? scene.faces
                                 : std::make_shared<const FaceTable>(face_table(mesh))) {
    find_seen(seen);
    ramp_ranges(materials);
    light_faces(materials);
    if (!flat_) light_vertices(materials);
    if (options.shadows && !options.lights.empty() && any_seen_) find_shadow_hierarchy(report);
  }

  // 3. The colour of triangle k at image point q, hazed; with shadows, each
  //    light's share is the fraction of the image points `shadow_points` (q
  //    itself when there are none) on the triangle from which it is seen, at
  //    the centroid of those points (exact for light that is linear across
  //    them).
  //    With `lit_by` (for q alone), whether each light reaches q, as
  //    tile_lights decided it beforehand for many points at once.
  glm::dvec3 surface(std::int32_t k, const glm::dvec2& q, std::span<const glm::dvec2> shadow_points,
                     std::uint64_t& rays, const char* lit_by = nullptr) const {
    const ProjectedTriangle& t = scene_.triangles[k];
    const FaceShade& face = faces_[t.face];
    const Material& m = *face.material;
    GroupLight light(groups_);
    const glm::dvec3 colour = interpolate(t, face, q, light.data());
    glm::dvec3 sum(0.0);
    if (!bvh_) {
      for (int g = 0; g < groups_; ++g) sum += light[g];
    } else {
      const glm::dvec2 only[1] = {q};
      const auto points = shadow_points.empty() ? std::span<const glm::dvec2>(only) : shadow_points;
      GroupLight other(groups_);
      for (int g = 0; g < groups_; ++g) {
        int lit = 0;
        glm::dvec2 centroid(0.0);
        for (const glm::dvec2& s : points)
          if (lit_by ? lit_by[g] != 0 : sees_light(t, face, s, options_.lights[g], rays)) {
            ++lit;
            centroid += s;
          }
        if (lit == 0) continue;
        if (lit == int(points.size()) && points.size() == 1) {
          sum += light[g];
          continue;
        }
        interpolate(t, face, centroid / double(lit), other.data());
        sum += double(lit) / double(points.size()) * other[g];
      }
    }
    glm::dvec3 result = options_.ambient * m.k_a * colour + m.k_d * colour * sum;
    if (options_.haze > 0.0) {
      const glm::dvec3 seen = world_point(t, q);
      const double distance = perspective_ ? glm::length(seen - view_.camera.eye)
                                           : glm::dot(seen - view_.camera.eye, view_.forward);
      result = glm::mix(result, horizon_, 1.0 - std::exp(-distance / options_.haze));
    }
    return result;
  }

  int groups() const { return groups_; }

  // How many pixels ahead the per-pixel loops fetch what surface() reads:
  // the pixel's triangle, then (half as far ahead, once it has arrived) its
  // face's and corners' records. Each pixel's reads miss the caches, and a
  // pixel's work is more than the processor looks ahead.
  static constexpr int kAhead = 6;
  void prefetch_triangle(std::int32_t k) const {
    if (k < 0) return;
    const char* t = reinterpret_cast<const char*>(&scene_.triangles[std::size_t(k)]);
    for (std::size_t b = 0; b < sizeof(ProjectedTriangle); b += 64) __builtin_prefetch(t + b);
    __builtin_prefetch(t + sizeof(ProjectedTriangle) - 1);
  }
  // For the i-th of a run of triangle ids (a row's pixels or fragments, in
  // order, up to `end`): the triangle kAhead further on, and the records of
  // the one kAhead / 2 further on.
  void prefetch_ahead(const std::int32_t* ids, std::size_t i, std::size_t end) const {
    if (i + kAhead < end) prefetch_triangle(ids[i + kAhead]);
    if (i + kAhead / 2 < end) prefetch_records(ids[i + kAhead / 2]);
  }
  void prefetch_records(std::int32_t k) const {
    if (k < 0) return;
    const ProjectedTriangle& t = scene_.triangles[std::size_t(k)];
    __builtin_prefetch(&faces_[std::size_t(t.face)]);
    if (flat_) return;
    for (int v : t.vertex)
      if (v >= 0) {
        __builtin_prefetch(vertex_record(v));
        __builtin_prefetch(vertex_record(v) + vertex_stride_ - 1);
      }
  }

  // With shadows, whether each light reaches the point seen at each pixel
  // centre of the tile: lit[p * groups + g] for the tile's pixel p (row by
  // row) and light g, by sees_light's rule, with the tile's shadow rays
  // made first, light by light, and tested together (neighbouring pixels'
  // rays toward one light walk the hierarchy alike). Empty without shadows.
  std::vector<char> tile_lights(const VisibilityBuffer& buffer, const PixelTiles::Tile& tile,
                                std::uint64_t& rays) const {
    if (!bvh_) return {};
    const int w = tile.x1 - tile.x0;
    std::vector<char> lit(std::size_t(w) * std::size_t(tile.y1 - tile.y0) * groups_, 0);
    std::vector<Ray> shadow;
    std::vector<std::size_t> place;
    for (int g = 0; g < groups_; ++g)
      for (int y = tile.y0; y < tile.y1; ++y)
        for (int x = tile.x0; x < tile.x1; ++x) {
          prefetch_ahead(&buffer.triangle[buffer.index(0, y)], std::size_t(x),
                         std::size_t(tile.x1));
          const std::int32_t k = buffer.triangle[buffer.index(x, y)];
          if (k < 0) continue;
          const ProjectedTriangle& t = scene_.triangles[k];
          const auto ray = shadow_ray(t, faces_[t.face], {x + 0.5, y + 0.5}, options_.lights[g]);
          if (!ray) continue;
          shadow.push_back(*ray);
          place.push_back(std::size_t((y - tile.y0) * w + (x - tile.x0)) * groups_ + g);
        }
    std::vector<char> blocked(shadow.size());
    RayStats work;
    bvh_->occluded(shadow, blocked, work);
    for (std::size_t r = 0; r < shadow.size(); ++r) lit[place[r]] = !blocked[r];
    rays += shadow.size();
    return lit;
  }

  // The background at image point q: the flat colour or the sky's.
  glm::dvec3 background(const glm::dvec2& q) const {
    if (!options_.sky) return options_.background;
    const glm::dvec3 d = glm::normalize(pixel_ray(view_, q.x, q.y).direction);
    return glm::mix(options_.sky->horizon, options_.sky->zenith, std::max(d.z, 0.0));
  }

 private:
  // What lighting a face seen needs.
  struct FaceShade {
    glm::dvec3 normal;  // unit, turned to the side the eye sees
    glm::dvec3 colour;  // its ramp's at the centroid (white without one)
    const Material* material;
    bool behind;  // seen from behind: its corners lit on their normals' far side
  };
  // A vertex seen is vertex_stride_ entries: its colour, its light per group
  // on the side its normal points to, then on the other side, and with
  // shadows its unit normal and its point.
  static constexpr int kVertexColour = 0, kVertexLight = 1;
  int vertex_normal() const { return kVertexLight + 2 * groups_; }
  int vertex_point() const { return kVertexLight + 2 * groups_ + 1; }
  const glm::dvec3* vertex_record(int v) const {
    return &vertices_[std::size_t(v) * vertex_stride_];
  }
  // The light of each group at one point: on the stack for up to 8 groups.
  class GroupLight {
   public:
    explicit GroupLight(int groups) {
      if (groups > int(stack_.size())) heap_.resize(std::size_t(groups));
    }
    glm::dvec3* data() { return heap_.empty() ? stack_.data() : heap_.data(); }
    glm::dvec3& operator[](int g) { return data()[g]; }

   private:
    std::array<glm::dvec3, 8> stack_;
    std::vector<glm::dvec3> heap_;
  };

  // The lights of group g: each light its own group with shadows, else one
  // group of all.
  std::span<const Light> group_lights(int g) const {
    return options_.shadows ? std::span<const Light>(options_.lights).subspan(std::size_t(g), 1)
                            : std::span<const Light>(options_.lights);
  }
  // The ramp's colour (white without one) at a point of height z and unit
  // normal n of a surface of material m.
  glm::dvec3 ramp_colour(const Material& m, double z, const glm::dvec3& n) const {
    if (!m.ramp) return glm::dvec3(1.0);
    double value = ramp_value(m.ramp->of, z, n);
    if (m.ramp->relative && m.ramp->of == RampOf::height) {
      glm::dvec2 range(0.0, 1.0);
      for (const auto& [material, r] : ranges_)
        if (material == &m) range = r;
      value = range.y > range.x ? (value - range.x) / (range.y - range.x) : 0.0;
    }
    return m.ramp->at(value);
  }
  // The light of each group at image point q of triangle t (of face
  // `face`) into `light`; returns the ramp's colour there.
  glm::dvec3 interpolate(const ProjectedTriangle& t, const FaceShade& face, const glm::dvec2& q,
                         glm::dvec3* light) const {
    if (flat_) {
      for (int g = 0; g < groups_; ++g) light[g] = face_light_[std::size_t(t.face) * groups_ + g];
      return face.colour;
    }
    const glm::dvec3 w = barycentric(t, q);
    const int lit_side = kVertexLight + (face.behind ? groups_ : 0);
    for (int g = 0; g < groups_; ++g) light[g] = glm::dvec3(0.0);
    glm::dvec3 colour(0.0);
    for (int i = 0; i < 3; ++i) {
      if (t.vertex[i] >= 0) {
        const glm::dvec3* vertex = vertex_record(t.vertex[i]);
        for (int g = 0; g < groups_; ++g) light[g] += w[i] * vertex[lit_side + g];
        colour += w[i] * vertex[kVertexColour];
      } else {  // a point made on the near plane: lit with the face's normal
        const glm::dvec3 p = view_.to_world(view_.from_image(t.p[i]));
        for (int g = 0; g < groups_; ++g)
          light[g] += w[i] * diffuse_light(p, face.normal, group_lights(g));
        colour += w[i] * ramp_colour(*face.material, p.z, face.normal);
      }
    }
    return colour;
  }
  // Barycentric weights of image point q in t, made perspective-correct: in
  // perspective the depth -scale / w is proportional to 1 / w, the weight of a
  // corner at distance w. (The areas of the three triangles that q makes with
  // the edges, normalized once: the triangle's own area cancels.)
  glm::dvec3 barycentric(const ProjectedTriangle& t, const glm::dvec2& q) const {
    const glm::dvec2 a(t.p[0]), b(t.p[1]), c(t.p[2]);
    glm::dvec3 w((b.x - q.x) * (c.y - q.y) - (b.y - q.y) * (c.x - q.x),
                 (c.x - q.x) * (a.y - q.y) - (c.y - q.y) * (a.x - q.x),
                 (a.x - q.x) * (b.y - q.y) - (a.y - q.y) * (b.x - q.x));
    if (perspective_) w *= glm::dvec3(t.p[0].z, t.p[1].z, t.p[2].z);
    return w * (1.0 / (w.x + w.y + w.z));
  }
  glm::dvec3 world_point(const ProjectedTriangle& t, const glm::dvec2& q) const {
    return view_.to_world(view_.from_image({q.x, q.y, t.depth_at(q)}));
  }
  // Whether the light reaches the point of t at image point q (the rule of
  // ShadingOptions::shadows).
  bool sees_light(const ProjectedTriangle& t, const FaceShade& face, const glm::dvec2& q,
                  const Light& light, std::uint64_t& rays) const {
    const std::optional<Ray> ray = shadow_ray(t, face, q, light);
    if (!ray) return false;
    ++rays;
    RayStats work;
    return !bvh_->occluded(*ray, work);
  }
  // The shadow ray of that rule, or none where the point is turned away from
  // the light (in its own shadow).
  std::optional<Ray> shadow_ray(const ProjectedTriangle& t, const FaceShade& face,
                                const glm::dvec2& q, const Light& light) const {
    glm::dvec3 p = world_point(t, q);
    glm::dvec3 n = face.normal;
    if (!flat_) {
      // Gouraud: the point raised onto the smooth surface the vertex normals
      // describe (Hanika, "Hacking the shadow terminator", 2021): toward each
      // corner's tangent plane where it lies below it, weighted as the
      // corner. The side is the interpolated normal's.
      const glm::dvec3 w = barycentric(t, q);
      const double side = face.behind ? -1.0 : 1.0;
      glm::dvec3 raise(0.0), smooth(0.0);
      for (int i = 0; i < 3; ++i) {
        if (t.vertex[i] < 0) {
          smooth += w[i] * n;
          continue;
        }
        const glm::dvec3* vertex = vertex_record(t.vertex[i]);
        const glm::dvec3 ni = side * vertex[vertex_normal()];
        raise += w[i] * std::max(0.0, glm::dot(vertex[vertex_point()] - p, ni)) * ni;
        smooth += w[i] * ni;
      }
      p += raise;
      n = smooth;
    }
    const glm::dvec3 toward = light.directional ? light.direction : light.position - p;
    if (!(glm::dot(n, toward) > 0.0)) return std::nullopt;  // turned away: in its own shadow
    // Off the face's plane on the side of the light, so that the face never
    // meets the ray.
    const glm::dvec3& plane = face.normal;
    const double away = glm::dot(plane, toward) > 0.0 ? 1.0 : -1.0;
    Ray ray;
    ray.origin = p + away * kShadowOffset * glm::length(p - view_.camera.eye) * plane;
    ray.direction = light.directional ? light.direction : light.position - ray.origin;
    ray.t_max = light.directional ? std::numeric_limits<double>::infinity() : 1.0;
    return ray;
  }

  // 1. The faces and (Gouraud) vertices of the triangles seen, marked in
  //    parallel (a vertex with the face that saw it: any one, as a vertex
  //    belongs to the faces of one object): only these are lit, so the cost
  //    of lighting follows the image. Each pixel's triangle is fetched a few
  //    pixels ahead.
  void find_seen(std::span<const std::int32_t> seen) {
    fill_parallel(face_seen_, mesh_.n_faces(), std::uint8_t{0});
    if (!flat_) fill_parallel(vertex_seen_, mesh_.n_vertices(), std::int32_t{-1});
    std::atomic<bool> any{false};
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, seen.size(), 1 << 14), [&](const auto& r) {
      bool found = false;
      for (std::size_t i = r.begin(); i < r.end(); ++i) {
        if (i + kAhead < r.end()) prefetch_triangle(seen[i + kAhead]);
        const std::int32_t k = seen[i];
        if (k < 0) continue;
        found = true;
        const ProjectedTriangle& t = scene_.triangles[k];
        std::atomic_ref<std::uint8_t>(face_seen_[t.face]).store(1, std::memory_order_relaxed);
        if (flat_) continue;
        for (int v : t.vertex)
          if (v >= 0)
            std::atomic_ref<std::int32_t>(vertex_seen_[v]).store(t.face, std::memory_order_relaxed);
      }
      if (found) any.store(true, std::memory_order_relaxed);
    });
    any_seen_ = any;
  }
  // `array` made n entries of `value`, in parallel.
  template <class T>
  static void fill_parallel(core::BigBuffer<T>& array, std::size_t n, T value) {
    array.resize(n);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1 << 16), [&](const auto& r) {
      std::fill(array.begin() + std::ptrdiff_t(r.begin()), array.begin() + std::ptrdiff_t(r.end()),
                value);
    });
  }
  // The height range of the faces of each material with a relative ramp.
  void ramp_ranges(std::span<const MaterialRange> materials) {
    auto relative = [](const Material& m) { return m.ramp && m.ramp->relative; };
    bool any = relative(options_.material);
    for (const MaterialRange& r : materials) any = any || (r.material && relative(*r.material));
    if (!any) return;
    for (auto f : mesh_.faces()) {
      const Material& m = material_of_face(materials, f.idx(), options_.material);
      if (!relative(m)) continue;
      auto at = std::find_if(ranges_.begin(), ranges_.end(),
                             [&](const auto& r) { return r.first == &m; });
      if (at == ranges_.end()) at = ranges_.insert(ranges_.end(), {&m, glm::dvec2(1e300, -1e300)});
      for (auto v : f.vertices()) {
        const double z = mesh_.point(v)[2];
        at->second = {std::min(at->second.x, z), std::max(at->second.y, z)};
      }
    }
  }
  // Unit normals of the faces seen, turned to the side the eye sees; their
  // materials, colours and (flat) their light at the centroids.
  void light_faces(std::span<const MaterialRange> materials) {
    faces_.resize(mesh_.n_faces());  // written for the faces seen only
    if (flat_) face_light_.resize(mesh_.n_faces() * std::size_t(groups_));
    const FaceTable& table = *faces_table_;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, mesh_.n_faces(), 4096),
                      [&](const auto& r) {
                        for (std::size_t f = r.begin(); f < r.end(); ++f) {
                          if (!face_seen_[f]) continue;
                          FaceShade& face = faces_[f];
                          const glm::dvec3& centroid = table.centroid[f];
                          const glm::dvec3 n = unit_or_zero(table.normal[f]);
                          face.behind = options_.two_sided && scene_.facing[f] == Facing::back;
                          face.normal = face.behind ? -n : n;
                          face.material = &material_of_face(materials, int(f), options_.material);
                          face.colour = ramp_colour(*face.material, centroid.z, n);
                          if (flat_)
                            for (int g = 0; g < groups_; ++g)
                              face_light_[f * groups_ + g] =
                                  diffuse_light(centroid, face.normal, group_lights(g));
                        }
                      });
  }
  // 2. Per vertex seen, its colour, normal and point, and the diffuse light
  //    on both sides of it (for the faces seen from the front and from
  //    behind); k_a and k_d are the face's, applied per pixel.
  void light_vertices(std::span<const MaterialRange> materials) {
    vertex_stride_ = std::size_t(vertex_normal()) + (options_.shadows ? 2 : 0);
    vertices_.resize(mesh_.n_vertices() * vertex_stride_);  // written for the vertices seen only
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, mesh_.n_vertices(), 4096), [&](const auto& r) {
          for (std::size_t i = r.begin(); i < r.end(); ++i) {
            if (vertex_seen_[i] < 0) continue;
            const auto v = mesh_.vertex_handle(int(i));
            const glm::dvec3 n = shading_normal(mesh_, v);
            const glm::dvec3 p = meshing::to_glm(mesh_.point(v));
            glm::dvec3* vertex = &vertices_[i * vertex_stride_];
            for (int g = 0; g < groups_; ++g)
              diffuse_light_both_sides(p, n, group_lights(g), vertex[kVertexLight + g],
                                       vertex[kVertexLight + groups_ + g]);
            const Material& m = material_of_face(materials, vertex_seen_[i], options_.material);
            vertex[kVertexColour] = ramp_colour(m, p.z, n);
            if (!options_.shadows) continue;
            vertex[vertex_normal()] = n;
            vertex[vertex_point()] = p;
          }
        });
  }
  // The hierarchy of the shadow rays: the options' when given, else built
  // once for the image.
  void find_shadow_hierarchy(ShadeReport* report) {
    if (options_.shadow_hierarchy) {
      bvh_ = options_.shadow_hierarchy;
      return;
    }
    own_bvh_.emplace(face_hierarchy(mesh_, report));
    bvh_ = &*own_bvh_;
  }

  const meshing::Polyhedron& mesh_;
  const ProjectedScene& scene_;
  const View& view_;
  const ShadingOptions& options_;
  bool flat_, perspective_;
  int groups_;
  glm::dvec3 horizon_;
  std::shared_ptr<const FaceTable> faces_table_;  // the scene's, or one made for a scene without
  // Per mesh face and vertex, written where seen only: large arrays, on
  // huge pages.
  core::BigBuffer<std::uint8_t> face_seen_;
  core::BigBuffer<std::int32_t> vertex_seen_;  // a face that saw the vertex, or -1
  bool any_seen_ = false;
  core::BigBuffer<FaceShade> faces_;
  core::BigBuffer<glm::dvec3> face_light_;  // flat: per face and group
  core::BigBuffer<glm::dvec3> vertices_;    // vertex_stride_ entries a vertex
  std::size_t vertex_stride_ = 0;
  std::vector<std::pair<const Material*, glm::dvec2>> ranges_;
  const Bvh* bvh_ = nullptr;
  std::optional<Bvh> own_bvh_;
};

}  // namespace

Bvh face_hierarchy(const meshing::Polyhedron& mesh, ShadeReport* report) {
  const auto start = std::chrono::steady_clock::now();
  core::BigBuffer<std::array<glm::dvec3, 3>> triangles;
  triangles.reserve(mesh.n_faces());
  for (auto f : mesh.faces()) {
    auto h = f.halfedge();
    const glm::dvec3 first = meshing::to_glm(mesh.point(h.from()));
    for (h = h.next(); h.to() != f.halfedge().from(); h = h.next())
      triangles.push_back(
          {first, meshing::to_glm(mesh.point(h.from())), meshing::to_glm(mesh.point(h.to()))});
  }
  Bvh bvh(triangles);
  if (report)
    report->shadow_build_ms +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return bvh;
}

meshing::Raster shade(const meshing::Polyhedron& mesh, const ProjectedScene& scene,
                      const VisibilityBuffer& buffer, const ShadingOptions& options,
                      std::span<const MaterialRange> materials, ShadeReport* report) {
  const Shader shader(mesh, scene, options, materials,
                      std::span<const std::int32_t>(buffer.triangle.data(), buffer.triangle.size()),
                      report);
  meshing::Raster image(buffer.width, buffer.height, 3);
  std::atomic<std::uint64_t> rays{0};
  const PixelTiles tiles(buffer.width, buffer.height);  // for the shadow rays
  tbb::parallel_for(0, tiles.count(), [&](int i) {
    std::uint64_t tile_rays = 0;
    const PixelTiles::Tile tile = tiles[i];
    const std::vector<char> lit = shader.tile_lights(buffer, tile, tile_rays);
    std::size_t p = 0;  // the tile's pixel, row by row, as tile_lights numbers them
    for (int y = tile.y0; y < tile.y1; ++y)
      for (int x = tile.x0; x < tile.x1; ++x, ++p) {
        const std::int32_t k = buffer.triangle[buffer.index(x, y)];
        shader.prefetch_ahead(&buffer.triangle[buffer.index(0, y)], std::size_t(x),
                              std::size_t(tile.x1));
        const glm::dvec2 q(x + 0.5, y + 0.5);
        const char* lit_by = lit.empty() ? nullptr : lit.data() + p * shader.groups();
        const glm::dvec3 colour =
            k < 0 ? shader.background(q) : shader.surface(k, q, {}, tile_rays, lit_by);
        for (int ch = 0; ch < 3; ++ch) image.at(x, y, ch) = static_cast<float>(colour[ch]);
      }
    rays += tile_rays;
  });
  if (report) report->shadow_rays += rays;
  return image;
}

meshing::Raster shade_fragments(const meshing::Polyhedron& mesh, const ProjectedScene& fine,
                                const FragmentBuffer& fragments, const ShadingOptions& options,
                                std::span<const MaterialRange> materials, ShadeReport* report) {
  const Shader shader(
      mesh, fine, options, materials,
      std::span<const std::int32_t>(fragments.triangle.data(), fragments.triangle.size()), report);
  const int s = fragments.samples;
  const std::uint64_t all = subsample_mask(s);
  // The count and the sum of the column offsets i of the bits set in a row
  // of a mask.
  std::array<int, 256> column_count{};
  std::array<double, 256> column_sum{};
  for (unsigned row = 0; row < (1u << s); ++row)
    for (int i = 0; i < s; ++i)
      if (row & (1u << i)) {
        ++column_count[row];
        column_sum[row] += i;
      }
  meshing::Raster image(fragments.width, fragments.height, 3);
  std::atomic<std::uint64_t> rays{0};
  const PixelTiles tiles(fragments.width, fragments.height);  // for the shadow rays
  tbb::parallel_for(0, tiles.count(), [&](int i) {
    std::uint64_t tile_rays = 0;
    std::vector<glm::dvec2> points;
    // The centroid of a mask's subsample centres (fine image coordinates)
    // and their count, row by row of the mask; with shadows also the
    // centres themselves, where the shadows are tested.
    int count = 0;
    auto centres = [&](int x, int y, std::uint64_t mask) {
      points.clear();
      glm::dvec2 sum(0.0);
      count = 0;
      for (int j = 0; j < s; ++j) {
        const auto row = static_cast<unsigned>((mask >> (j * s)) & ((1u << s) - 1u));
        if (row == 0) continue;
        const int n = column_count[row];
        sum +=
            glm::dvec2(n * (s * double(x) + 0.5) + column_sum[row], n * (s * double(y) + j + 0.5));
        count += n;
      }
      if (options.shadows)
        for (std::uint64_t m = mask; m != 0; m &= m - 1) {
          const int b = std::countr_zero(m);
          points.emplace_back(s * double(x) + b % s + 0.5, s * double(y) + b / s + 0.5);
        }
      return sum / double(count);
    };
    const PixelTiles::Tile tile = tiles[i];
    for (int y = tile.y0; y < tile.y1; ++y) {
      // The fragments of the tile's row, one after another.
      const std::uint32_t row_end = fragments.first[fragments.index(tile.x1 - 1, y) + 1];
      for (int x = tile.x0; x < tile.x1; ++x) {
        const std::size_t p = fragments.index(x, y);
        glm::dvec3 sum(0.0);
        std::uint64_t covered = 0;
        for (std::uint32_t f = fragments.first[p]; f < fragments.first[p + 1]; ++f) {
          shader.prefetch_ahead(fragments.triangle.data(), f, row_end);
          const std::uint64_t mask = fragments.mask[f];
          covered |= mask;
          const glm::dvec2 q = centres(x, y, mask);
          sum += double(count) * shader.surface(fragments.triangle[f], q, points, tile_rays);
        }
        if (covered != all) {
          const glm::dvec2 q = centres(x, y, all & ~covered);
          sum += double(count) * shader.background(q);
        }
        const glm::dvec3 colour = sum / double(s * s);
        for (int ch = 0; ch < 3; ++ch) image.at(x, y, ch) = static_cast<float>(colour[ch]);
      }
    }
    rays += tile_rays;
  });
  if (report) report->shadow_rays += rays;
  return image;
}

}  // namespace sightline::visibility
