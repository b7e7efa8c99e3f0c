// Ray casting (Appel, "Some techniques for shading machine renderings of
// solids", 1968; with a bounding volume hierarchy, Rubin and Whitted 1980).
//   1. Build the hierarchy over the triangles in world space (once per scene).
//   2. For each pixel, the ray from the near plane through its centre.
//   3. The nearest triangle the ray meets, front to back through the tree.
#include "visibility/ray_casting.h"

#include <algorithm>
#include <atomic>
#include <chrono>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/progress.h"
#include "visibility/pixel_tiles.h"

namespace sightline::visibility {

Ray pixel_ray(const View& view, double px, double py) {
  Ray ray;
  ray.origin = view.to_world(view.from_image({px, py, view.near_depth()}));
  ray.direction = view.camera.projection == Projection::perspective ? ray.origin - view.camera.eye
                                                                    : view.forward;
  return ray;
}

VisibilityBuffer cast_rays(const Bvh& bvh, const View& view, SolverStats& stats) {
  VisibilityBuffer buffer(view.camera.width, view.camera.height);
  std::atomic<std::uint64_t> hits{0}, nodes{0}, tests{0};
  const PixelTiles tiles(buffer.width, buffer.height);
  core::ProgressTask progress("ray casting", tiles.count());
  tbb::parallel_for(tbb::blocked_range<int>(0, tiles.count(), 8), [&](const auto& range) {
    RayStats work;
    std::uint64_t found = 0;
    for (int t = range.begin(); t < range.end(); ++t) {
      const PixelTiles::Tile tile = tiles[t];
      for (int y = tile.y0; y < tile.y1; ++y)
        for (int x = tile.x0; x < tile.x1; ++x) {
          // 2. The pixel's ray; 3. its nearest hit.
          const Ray ray = pixel_ray(view, x + 0.5, y + 0.5);
          const auto hit = bvh.intersect(ray, work);
          if (!hit) continue;
          ++found;
          const std::size_t i = buffer.index(x, y);
          buffer.triangle[i] = static_cast<std::int32_t>(hit->triangle);
          buffer.depth[i] = view.to_image(view.to_view(ray.origin + hit->t * ray.direction)).z;
        }
    }
    progress.advance(range.size());
    hits += found;
    nodes += work.nodes;
    tests += work.triangles;
  });
  stats.add("rays", std::uint64_t(buffer.width) * std::uint64_t(buffer.height));
  stats.add("hits", hits);
  stats.add("nodes", nodes);
  stats.add("triangle_tests", tests);
  return buffer;
}

VisibilityBuffer solve_ray_casting(const ProjectedScene& scene, SolverStats& stats) {
  // 1. The hierarchy.
  const auto start = std::chrono::steady_clock::now();
  const Bvh bvh(world_triangles(scene));
  stats.build_ms +=
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  stats.add("bvh_nodes", bvh.node_count());
  stats.add("bvh_depth", static_cast<std::uint64_t>(bvh.depth()));
  VisibilityBuffer buffer = cast_rays(bvh, scene.view, stats);
  depths_from_planes(scene, buffer);
  return buffer;
}

}  // namespace sightline::visibility
