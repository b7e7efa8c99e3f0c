// Ambient and diffuse illumination (Lambert; Foley, van Dam, Feiner, Hughes,
// "Computer Graphics", 16.1-16.2) with flat and Gouraud (1971) shading,
// applied to a visibility buffer so that every solver is lit alike.
//   1. Unit face normals; vertex normals from the mesh or the faces around.
//   2. Intensities: per face at its centroid (flat) or per vertex (Gouraud),
//      for the side of the face the eye sees.
//   3. Per pixel, the intensity of its triangle: the face's, or the corners'
//      interpolated with perspective-correct barycentric weights.
#include "visibility/shading.h"

#include <algorithm>
#include <cmath>

#include <tbb/parallel_for.h>

#include "visibility/edge_selection.h"

namespace sightline::visibility {

namespace {

glm::dvec3 unit_or_zero(const glm::dvec3& v) {
  const double length = glm::length(v);
  return length > 0.0 && std::isfinite(length) ? v / length : glm::dvec3(0.0);
}

}  // namespace

glm::dvec3 illuminate(const glm::dvec3& point, const glm::dvec3& normal,
                      const ShadingOptions& options) {
  glm::dvec3 intensity = options.ambient * options.k_a;
  for (const Light& light : options.lights) {
    glm::dvec3 to_light;
    double attenuation = 1.0;
    if (light.directional) {
      to_light = unit_or_zero(light.direction);
    } else {
      to_light = light.position - point;
      const double d = glm::length(to_light);
      to_light = unit_or_zero(to_light);
      const glm::dvec3& c = options.attenuation;
      attenuation = std::min(1.0, 1.0 / (c.x + c.y * d + c.z * d * d));
    }
    const double cosine = glm::dot(normal, to_light);
    if (cosine > 0.0) intensity += attenuation * cosine * light.intensity * options.k_d;
  }
  return intensity;
}

meshing::Raster shade(const meshing::Polyhedron& mesh, const ProjectedScene& scene,
                      const VisibilityBuffer& buffer, const ShadingOptions& options) {
  const std::size_t faces = mesh.n_faces(), vertices = mesh.n_vertices();
  const View& view = scene.view;
  // 1. Normals. A face seen from behind (an open surface) is lit on the side
  //    the eye sees.
  std::vector<glm::dvec3> face_normals(faces), centroids(faces);
  tbb::parallel_for(std::size_t{0}, faces, [&](std::size_t f) {
    face_normals[f] = unit_or_zero(face_normal(mesh, mesh.face_handle(int(f)), &centroids[f]));
  });
  auto seen_from_behind = [&](std::size_t f) {
    return options.two_sided && scene.facing[f] == Facing::back;
  };

  // 2. Intensities per face or per vertex (both sides of a vertex, for the
  //    faces seen from the front and from behind).
  std::vector<glm::dvec3> face_intensity, vertex_front, vertex_back;
  if (options.model == ShadingModel::flat) {
    face_intensity.resize(faces);
    tbb::parallel_for(std::size_t{0}, faces, [&](std::size_t f) {
      const glm::dvec3 n = seen_from_behind(f) ? -face_normals[f] : face_normals[f];
      face_intensity[f] = illuminate(centroids[f], n, options);
    });
  } else {
    vertex_front.resize(vertices);
    vertex_back.resize(vertices);
    const bool mesh_normals = mesh.has_vertex_normals();
    tbb::parallel_for(std::size_t{0}, vertices, [&](std::size_t i) {
      const auto v = mesh.vertex_handle(int(i));
      glm::dvec3 n = mesh_normals ? unit_or_zero(meshing::to_glm(mesh.normal(v))) : glm::dvec3(0.0);
      if (n == glm::dvec3(0.0)) {
        glm::dvec3 sum(0.0);
        for (auto f : mesh.vf_range(v)) sum += face_normal(mesh, f);
        n = unit_or_zero(sum);
      }
      const glm::dvec3 p = meshing::to_glm(mesh.point(v));
      vertex_front[i] = illuminate(p, n, options);
      vertex_back[i] = illuminate(p, -n, options);
    });
  }

  // 3. Per pixel.
  meshing::Raster image(buffer.width, buffer.height, 3);
  const bool perspective = view.camera.projection == Projection::perspective;
  tbb::parallel_for(0, buffer.height, [&](int y) {
    for (int x = 0; x < buffer.width; ++x) {
      const std::int32_t k = buffer.triangle[buffer.index(x, y)];
      glm::dvec3 colour = options.background;
      if (k >= 0) {
        const ProjectedTriangle& t = scene.triangles[k];
        const bool behind = seen_from_behind(t.face);
        if (options.model == ShadingModel::flat) {
          colour = face_intensity[t.face];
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
          colour = glm::dvec3(0.0);
          for (int i = 0; i < 3; ++i) {
            glm::dvec3 corner;
            if (t.vertex[i] >= 0) {
              corner = behind ? vertex_back[t.vertex[i]] : vertex_front[t.vertex[i]];
            } else {  // a point made on the near plane: lit with the face's normal
              const glm::dvec3 p = view.to_world(view.from_image(t.p[i]));
              corner =
                  illuminate(p, behind ? -face_normals[t.face] : face_normals[t.face], options);
            }
            colour += w[i] * corner;
          }
        }
      }
      for (int ch = 0; ch < 3; ++ch) image.at(x, y, ch) = static_cast<float>(colour[ch]);
    }
  });
  return image;
}

}  // namespace sightline::visibility
