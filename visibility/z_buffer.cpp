// The z-buffer (Catmull, "A Subdivision Algorithm for Computer Display of
// Curved Surfaces", 1974; Foley et al. 15.4), its triangles split into runs
// done in parallel, each into a buffer of its own, then merged.
//   1. Clear the depth buffers to infinity and the triangle buffers to none.
//   2. Scan-convert each triangle of a run with the shared fill rule.
//   3. At each covered pixel centre, evaluate the triangle's depth plane and
//      keep the triangle where it is nearer than the buffer.
//   4. Merge the runs' buffers pixel by pixel: the nearer, and of equal
//      depths the earlier run's, so that every pixel is what one loop over
//      all the triangles in order would leave (the earliest of the nearest).
#include "visibility/z_buffer.h"

#include <algorithm>
#include <atomic>
#include <vector>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "core/progress.h"
#include "visibility/scan_convert.h"

namespace sightline::visibility {

namespace {

// The most bytes the runs' extra buffers may take.
constexpr double kMaxRunBytes = 512.0 * 1024 * 1024;

}  // namespace

VisibilityBuffer solve_z_buffer(const ProjectedScene& scene, SolverStats& stats) {
  const Camera& camera = scene.view.camera;
  const PixelRect image{0, 0, camera.width, camera.height};
  const std::size_t width = static_cast<std::size_t>(camera.width);
  const double pixels = double(camera.width) * double(camera.height);
  // As many runs as threads (at most 4), while their buffers stay small and
  // each run has triangles enough to pay for clearing and merging a buffer
  // (a triangle's setup costs about what two pixels' do).
  int runs = std::clamp(tbb::this_task_arena::max_concurrency(), 1, 4);
  while (runs > 1 &&
         (double(runs - 1) * pixels * 12.0 > kMaxRunBytes ||
          double(scene.triangles.size()) < double(runs) * std::max(65536.0, pixels / 2)))
    --runs;
  // 1. Cleared buffers.
  std::vector<VisibilityBuffer> buffers;
  buffers.reserve(std::size_t(runs));
  for (int r = 0; r < runs; ++r) buffers.emplace_back(camera.width, camera.height);
  std::atomic<std::uint64_t> tests{0}, writes{0};
  core::ProgressTask progress("zbuffer solver", static_cast<double>(scene.triangles.size()));
  const std::size_t n = scene.triangles.size();
  tbb::parallel_for(0, runs, [&](int run) {
    std::int32_t* ids = buffers[std::size_t(run)].triangle.data();
    double* depth = buffers[std::size_t(run)].depth.data();
    std::uint64_t run_tests = 0, run_writes = 0;
    const std::size_t begin = n * std::size_t(run) / std::size_t(runs),
                      end = n * std::size_t(run + 1) / std::size_t(runs);
    constexpr std::size_t kReportEvery = 4096;  // triangles
    for (std::size_t k = begin; k < end; ++k) {
      if ((k - begin) % kReportEvery == kReportEvery - 1) progress.advance(kReportEvery);
      const ProjectedTriangle& t = scene.triangles[k];
      const auto id = static_cast<std::int32_t>(k);
      // 2. The covered runs of each row.
      scan_convert_triangle({t.p[0].x, t.p[0].y}, {t.p[1].x, t.p[1].y}, {t.p[2].x, t.p[2].y}, image,
                            [&](int row, int x0, int x1) {
                              // 3. The depth test at each centre.
                              const double yc = row + 0.5;
                              const std::size_t offset = row * width;
                              run_tests += static_cast<std::uint64_t>(x1 - x0);
                              for (int x = x0; x < x1; ++x) {
                                const double z = t.depth_at({x + 0.5, yc});
                                if (z < depth[offset + x]) {
                                  depth[offset + x] = z;
                                  ids[offset + x] = id;
                                  ++run_writes;
                                }
                              }
                            });
    }
    tests += run_tests;
    writes += run_writes;
  });
  // 4. The later runs merged into the first.
  VisibilityBuffer& out = buffers.front();
  tbb::parallel_for(0, camera.height, [&](int y) {
    for (std::size_t i = out.index(0, y); i < out.index(0, y) + width; ++i)
      for (std::size_t r = 1; r < buffers.size(); ++r)
        if (buffers[r].depth[i] < out.depth[i]) {
          out.depth[i] = buffers[r].depth[i];
          out.triangle[i] = buffers[r].triangle[i];
        }
  });
  stats.add("depth_tests", tests);
  stats.add("writes", writes);
  return std::move(out);
}

}  // namespace sightline::visibility
