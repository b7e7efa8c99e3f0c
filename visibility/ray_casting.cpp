// Ray casting (Appel, "Some techniques for shading machine renderings of
// solids", 1968; with a bounding volume hierarchy, Rubin and Whitted 1980).
//   1. Build the hierarchy over the triangles in world space (once per scene).
//   2. For each pixel, the ray from the near plane through its centre.
//   3. The nearest triangle the ray meets, front to back through the tree.
#include "visibility/ray_casting.h"

#include <algorithm>
#include <array>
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
  constexpr int kBlock = 8;  // pixels a side of the blocks whose rays walk together
  VisibilityBuffer buffer(view.camera.width, view.camera.height);
  std::atomic<std::uint64_t> hits{0}, nodes{0}, tests{0};
  const PixelTiles tiles(buffer.width, buffer.height);
  core::ProgressTask progress("ray casting", tiles.count());
  tbb::parallel_for(tbb::blocked_range<int>(0, tiles.count(), 8), [&](const auto& range) {
    RayStats work;
    std::uint64_t found = 0;
    std::array<Ray, kBlock * kBlock> rays;
    std::array<std::optional<RayHit>, kBlock * kBlock> nearest;
    for (int t = range.begin(); t < range.end(); ++t) {
      const PixelTiles::Tile tile = tiles[t];
      for (int by = tile.y0; by < tile.y1; by += kBlock)
        for (int bx = tile.x0; bx < tile.x1; bx += kBlock) {
          // 2. The rays of a block of pixels; 3. their nearest hits, found
          // together.
          const int w = std::min(kBlock, tile.x1 - bx), h = std::min(kBlock, tile.y1 - by);
          for (int j = 0; j < h; ++j)
            for (int i = 0; i < w; ++i)
              rays[std::size_t(j * w + i)] = pixel_ray(view, bx + i + 0.5, by + j + 0.5);
          const std::size_t n = std::size_t(w) * std::size_t(h);
          bvh.intersect(std::span(rays.data(), n), std::span(nearest.data(), n), work);
          for (int j = 0; j < h; ++j)
            for (int i = 0; i < w; ++i) {
              const std::size_t k = std::size_t(j * w + i);
              if (!nearest[k]) continue;
              ++found;
              const std::size_t at = buffer.index(bx + i, by + j);
              buffer.triangle[at] = static_cast<std::int32_t>(nearest[k]->triangle);
              buffer.depth[at] =
                  view.to_image(view.to_view(rays[k].origin + nearest[k]->t * rays[k].direction)).z;
            }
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
