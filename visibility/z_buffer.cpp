// The z-buffer (Catmull, "A Subdivision Algorithm for Computer Display of
// Curved Surfaces", 1974; Foley et al. 15.4).
//   1. Clear the depth buffer to infinity and the triangle buffer to none.
//   2. Scan-convert each triangle with the shared fill rule.
//   3. At each covered pixel centre, evaluate the triangle's depth plane and
//      keep the triangle where it is nearer than the buffer.
#include "visibility/z_buffer.h"

#include "core/progress.h"
#include "visibility/scan_convert.h"

namespace sightline::visibility {

VisibilityBuffer solve_z_buffer(const ProjectedScene& scene, SolverStats& stats) {
  const Camera& camera = scene.view.camera;
  // 1. Cleared buffers.
  VisibilityBuffer buffer(camera.width, camera.height);
  const PixelRect image{0, 0, camera.width, camera.height};
  std::uint64_t tests = 0, writes = 0;
  std::int32_t* ids = buffer.triangle.data();
  double* depth = buffer.depth.data();
  const std::size_t width = static_cast<std::size_t>(camera.width);
  constexpr std::size_t kReportEvery = 4096;  // triangles
  core::ProgressTask progress("zbuffer solver", static_cast<double>(scene.triangles.size()));
  for (std::size_t k = 0; k < scene.triangles.size(); ++k) {
    if (k % kReportEvery == kReportEvery - 1) progress.advance(kReportEvery);
    const ProjectedTriangle& t = scene.triangles[k];
    const auto id = static_cast<std::int32_t>(k);
    // 2. The covered runs of each row.
    scan_convert_triangle({t.p[0].x, t.p[0].y}, {t.p[1].x, t.p[1].y}, {t.p[2].x, t.p[2].y}, image,
                          [&](int row, int x0, int x1) {
                            // 3. The depth test at each centre.
                            const double yc = row + 0.5;
                            const std::size_t offset = row * width;
                            tests += static_cast<std::uint64_t>(x1 - x0);
                            for (int x = x0; x < x1; ++x) {
                              const double z = t.depth_at({x + 0.5, yc});
                              if (z < depth[offset + x]) {
                                depth[offset + x] = z;
                                ids[offset + x] = id;
                                ++writes;
                              }
                            }
                          });
  }
  stats.add("depth_tests", tests);
  stats.add("writes", writes);
  return buffer;
}

}  // namespace sightline::visibility
