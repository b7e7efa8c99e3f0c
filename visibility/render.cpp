#include "visibility/render.h"

#include <chrono>
#include <limits>
#include <string>

#include "core/input_error.h"

namespace sightline::visibility {

std::vector<Light> default_lights(const View& view) {
  const glm::dvec3 right = glm::normalize(glm::cross(view.forward, view.camera.up));
  const glm::dvec3 up = glm::cross(right, view.forward);
  Light light;
  light.directional = true;
  light.direction = -0.6 * view.forward + up - 0.8 * right;
  light.intensity = glm::dvec3(0.85);
  return {light};
}

std::size_t covered_pixels(const Rendering& rendering) {
  std::size_t covered = 0;
  if (rendering.buffer.width == 0) {
    const auto& first = rendering.fragments.first;
    for (std::size_t p = 0; p + 1 < first.size(); ++p) covered += first[p + 1] > first[p];
  } else {
    for (auto k : rendering.buffer.triangle) covered += k >= 0;
  }
  return covered;
}

meshing::Raster face_id_image(const ProjectedScene& scene, const VisibilityBuffer& buffer) {
  meshing::Raster image(buffer.width, buffer.height, 3, 1.0f);
  for (int y = 0; y < buffer.height; ++y)
    for (int x = 0; x < buffer.width; ++x) {
      const std::int32_t k = buffer.triangle[buffer.index(x, y)];
      if (k < 0) continue;
      // A 32-bit mix of the face index (the finalizer of MurmurHash3).
      std::uint32_t h = static_cast<std::uint32_t>(scene.triangles[k].face) + 0x9e3779b9u;
      h = (h ^ (h >> 16)) * 0x85ebca6bu;
      h = (h ^ (h >> 13)) * 0xc2b2ae35u;
      h ^= h >> 16;
      for (int c = 0; c < 3; ++c)
        image.at(x, y, c) = 0.15f + 0.7f * static_cast<float>((h >> (8 * c)) & 255u) / 255.0f;
    }
  return image;
}

meshing::Raster face_depth_image(const ProjectedScene& scene, const VisibilityBuffer& buffer) {
  meshing::Raster image(buffer.width, buffer.height, 2);
  for (int y = 0; y < buffer.height; ++y)
    for (int x = 0; x < buffer.width; ++x) {
      const auto k = buffer.triangle[buffer.index(x, y)];
      image.at(x, y, 0) = k < 0 ? -1.0f : static_cast<float>(scene.triangles[k].face);
      image.at(x, y, 1) = k < 0 ? std::numeric_limits<float>::infinity()
                                : static_cast<float>(View::distance(scene.view.from_image(
                                      {x + 0.5, y + 0.5, buffer.depth[buffer.index(x, y)]})));
    }
  return image;
}

Rendering render(const meshing::Polyhedron& mesh, const View& view,
                 const HiddenSurfaceSolver& solver, const ShadingOptions& shading, int antialias) {
  return render(borrow_world(mesh), view, solver, shading, antialias);
}

namespace {

// Each pixel the mean of its factor x factor block (linear light).
meshing::Raster box_filter(const meshing::Raster& fine, int factor) {
  meshing::Raster out(fine.width / factor, fine.height / factor, fine.channels);
  const float weight = 1.0f / float(factor * factor);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      for (int c = 0; c < fine.channels; ++c) {
        double sum = 0.0;
        for (int j = 0; j < factor; ++j)
          for (int i = 0; i < factor; ++i) sum += fine.at(factor * x + i, factor * y + j, c);
        out.at(x, y, c) = float(sum) * weight;
      }
  return out;
}

// The view at `samples` times the size: each pixel's subsamples its pixels.
View subsample_view(const View& view, int samples) {
  if (samples == 1) return view;
  Camera c = view.camera;
  c.width *= samples;
  c.height *= samples;
  return make_view(c);
}

}  // namespace

Rendering render(const World& world, const View& view, const HiddenSurfaceSolver& solver,
                 const ShadingOptions& shading, int antialias) {
  if (antialias < 1 || antialias > kMaxAntialias)
    throw core::InputError("antialias " + std::to_string(antialias) + ": expected 1 to " +
                           std::to_string(kMaxAntialias) + " subsamples a side");
  const View fine = subsample_view(view, antialias);
  if (antialias > 1 && !solver.fragments) {
    Rendering r = render(world, fine, solver, shading, 1);
    const auto start = std::chrono::steady_clock::now();
    r.image = box_filter(r.image, antialias);
    r.shade_ms +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return r;
  }
  const meshing::Polyhedron& mesh = *world.mesh;
  const std::vector<MaterialRange> materials = material_ranges(world);
  using clock = std::chrono::steady_clock;
  auto ms = [](clock::time_point from, clock::time_point to) {
    return std::chrono::duration<double, std::milli>(to - from).count();
  };
  Rendering r;
  const auto start = clock::now();
  SceneOptions options = with_components(world, {});
  options.line_queries = false;
  options.faces = face_table(world);
  r.scene = project_scene(mesh, fine, options);
  const auto projected = clock::now();
  if (solver.fragments) {
    r.fragments = solver.fragments(r.scene, antialias, r.stats);
    if (antialias == 1) r.buffer = subsample_buffer(r.scene, r.fragments);
  } else {
    r.buffer = solver.solve(r.scene, r.stats);
  }
  const auto solved = clock::now();
  ShadingOptions lit = shading;
  if (lit.lights.empty()) lit.lights = default_lights(view);
  std::shared_ptr<const Bvh> shadow_rays;
  if (lit.shadows && !lit.shadow_hierarchy) {
    shadow_rays = shadow_hierarchy(world, &r.shading);
    lit.shadow_hierarchy = shadow_rays.get();
  }
  r.image = solver.fragments
                ? shade_fragments(mesh, r.scene, r.fragments, lit, materials, &r.shading)
                : shade(mesh, r.scene, r.buffer, lit, materials, &r.shading);
  const auto shaded = clock::now();
  r.project_ms = ms(start, projected);
  r.solve_ms = ms(projected, solved) - r.stats.build_ms;
  r.shade_ms = ms(solved, shaded);
  return r;
}

}  // namespace sightline::visibility
