// Ambient and diffuse illumination (Lambert; Foley, van Dam, Feiner, Hughes,
// "Computer Graphics", 16.1-16.2) with flat and Gouraud (1971) shading,
// applied to a visibility buffer so that every solver is lit alike.
//   1. The faces seen in the buffer: their unit normals, turned to the side
//      the eye sees, and (flat) their intensities at their centroids.
//   2. Gouraud: the intensities of the vertices seen, with the mesh's vertex
//      normals or the faces' around them.
//   3. Per pixel, the intensity of its triangle: the face's, or the corners'
//      interpolated with perspective-correct barycentric weights.
#include "visibility/shading.h"

#include <algorithm>
#include <cmath>
#include <iterator>

#include <tbb/parallel_for.h>

#include "visibility/edge_selection.h"
#include "visibility/ray_casting.h"

namespace sightline::visibility {

namespace {

glm::dvec3 unit_or_zero(const glm::dvec3& v) {
  const double length = glm::length(v);
  return length > 0.0 && std::isfinite(length) ? v / length : glm::dvec3(0.0);
}

}  // namespace

glm::dvec3 diffuse_light(const glm::dvec3& point, const glm::dvec3& normal,
                         std::span<const Light> lights) {
  glm::dvec3 sum(0.0);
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
    if (cosine > 0.0) sum += attenuation * cosine * light.intensity;
  }
  return sum;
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

meshing::Raster shade(const meshing::Polyhedron& mesh, const ProjectedScene& scene,
                      const VisibilityBuffer& buffer, const ShadingOptions& options,
                      std::span<const MaterialRange> materials) {
  const View& view = scene.view;
  const bool flat = options.model == ShadingModel::flat;
  // 1. What is seen: the faces and (for Gouraud) the vertices of the
  //    triangles in the buffer, numbered densely. Only these are lit, so the
  //    cost follows the image, not the mesh.
  std::vector<std::int32_t> face_slot(mesh.n_faces(), -1), vertex_slot;
  std::vector<int> faces, vertices;
  if (!flat) vertex_slot.assign(mesh.n_vertices(), -1);
  for (const std::int32_t k : buffer.triangle) {
    if (k < 0) continue;
    const ProjectedTriangle& t = scene.triangles[k];
    if (face_slot[t.face] < 0) {
      face_slot[t.face] = static_cast<std::int32_t>(faces.size());
      faces.push_back(t.face);
    }
    if (flat) continue;
    for (int v : t.vertex)
      if (v >= 0 && vertex_slot[v] < 0) {
        vertex_slot[v] = static_cast<std::int32_t>(vertices.size());
        vertices.push_back(v);
      }
  }
  // The material of each face seen.
  std::vector<const Material*> face_material(faces.size());
  for (std::size_t i = 0; i < faces.size(); ++i)
    face_material[i] = &material_of_face(materials, faces[i], options.material);
  auto seen_from_behind = [&](int f) {
    return options.two_sided && scene.facing[f] == Facing::back;
  };
  // Unit normals of the faces seen, turned to the side the eye sees; for flat
  // shading their intensities at the centroids.
  std::vector<glm::dvec3> face_normals(faces.size()), face_intensity(flat ? faces.size() : 0);
  tbb::parallel_for(std::size_t{0}, faces.size(), [&](std::size_t i) {
    glm::dvec3 centroid;
    const glm::dvec3 n = unit_or_zero(face_normal(mesh, mesh.face_handle(faces[i]), &centroid));
    face_normals[i] = seen_from_behind(faces[i]) ? -n : n;
    if (flat) face_intensity[i] = illuminate(centroid, face_normals[i], *face_material[i], options);
  });
  // 2. Gouraud: the diffuse light on both sides of each vertex seen, for the
  //    faces seen from the front and from behind (k_a and k_d are the face's,
  //    applied per pixel: a vertex belongs to the faces of one object).
  std::vector<glm::dvec3> vertex_front(vertices.size()), vertex_back(vertices.size());
  tbb::parallel_for(std::size_t{0}, vertices.size(), [&](std::size_t i) {
    const auto v = mesh.vertex_handle(vertices[i]);
    const glm::dvec3 n = shading_normal(mesh, v);
    const glm::dvec3 p = meshing::to_glm(mesh.point(v));
    vertex_front[i] = diffuse_light(p, n, options.lights);
    vertex_back[i] = diffuse_light(p, -n, options.lights);
  });

  // 3. Per pixel; then the sky behind and the haze in front.
  meshing::Raster image(buffer.width, buffer.height, 3);
  const bool perspective = view.camera.projection == Projection::perspective;
  const glm::dvec3 horizon = options.sky ? options.sky->horizon : options.background;
  tbb::parallel_for(0, buffer.height, [&](int y) {
    for (int x = 0; x < buffer.width; ++x) {
      const std::int32_t k = buffer.triangle[buffer.index(x, y)];
      glm::dvec3 colour = options.background;
      if (k < 0 && options.sky) {
        const glm::dvec3 d = glm::normalize(pixel_ray(view, x + 0.5, y + 0.5).direction);
        colour = glm::mix(options.sky->horizon, options.sky->zenith, std::max(d.z, 0.0));
      }
      if (k >= 0) {
        const ProjectedTriangle& t = scene.triangles[k];
        const std::int32_t slot = face_slot[t.face];
        if (flat) {
          colour = face_intensity[slot];
        } else {
          // Barycentric weights of the pixel centre in the image, made
          // perspective-correct: in perspective the depth -scale / w is
          // proportional to 1 / w, the weight of a corner at distance w.
          const glm::dvec2 q(x + 0.5, y + 0.5);
          const glm::dvec2 a(t.p[0]), b(t.p[1]), c(t.p[2]);
          const double area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
          glm::dvec3 w((b.x - q.x) * (c.y - q.y) - (b.y - q.y) * (c.x - q.x),
                       (c.x - q.x) * (a.y - q.y) - (c.y - q.y) * (a.x - q.x),
                       (a.x - q.x) * (b.y - q.y) - (a.y - q.y) * (b.x - q.x));
          w /= area;
          if (perspective) w *= glm::dvec3(t.p[0].z, t.p[1].z, t.p[2].z);
          w /= w.x + w.y + w.z;
          const bool behind = seen_from_behind(t.face);
          glm::dvec3 light(0.0);
          for (int i = 0; i < 3; ++i) {
            glm::dvec3 corner;
            if (t.vertex[i] >= 0) {
              const std::int32_t v = vertex_slot[t.vertex[i]];
              corner = behind ? vertex_back[v] : vertex_front[v];
            } else {  // a point made on the near plane: lit with the face's normal
              const glm::dvec3 p = view.to_world(view.from_image(t.p[i]));
              corner = diffuse_light(p, face_normals[slot], options.lights);
            }
            light += w[i] * corner;
          }
          const Material& m = *face_material[slot];
          colour = options.ambient * m.k_a + m.k_d * light;
        }
        if (options.haze > 0.0) {
          const glm::dvec3 seen =
              view.to_world(view.from_image({x + 0.5, y + 0.5, buffer.depth[buffer.index(x, y)]}));
          const double distance = perspective ? glm::length(seen - view.camera.eye)
                                              : glm::dot(seen - view.camera.eye, view.forward);
          colour = glm::mix(colour, horizon, 1.0 - std::exp(-distance / options.haze));
        }
      }
      for (int ch = 0; ch < 3; ++ch) image.at(x, y, ch) = static_cast<float>(colour[ch]);
    }
  });
  return image;
}

}  // namespace sightline::visibility
