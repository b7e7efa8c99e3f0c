// Every hidden-surface solver renders the same image: on each test scene, the
// face seen at every pixel is the z-buffer's, except at ties (a pixel centre
// within rounding of an edge of one of the two triangles, or where the two
// faces' depths agree), which are counted and bounded.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/render_scenes.h"
#include "visibility/scan_convert.h"
#include "visibility/solvers.h"
#include "visibility/z_buffer.h"

namespace sightline::visibility {
namespace {

using test::RenderScene;

// The distance in pixels from q to the nearest edge of the triangle's projection.
double edge_distance(const ProjectedTriangle& t, const glm::dvec2& q) {
  double d = 1e300;
  for (int i = 0; i < 3; ++i) {
    const glm::dvec2 a(t.p[i]), b(t.p[(i + 1) % 3]);
    const glm::dvec2 ab = b - a;
    const double s = std::clamp(glm::dot(q - a, ab) / std::max(glm::dot(ab, ab), 1e-300), 0.0, 1.0);
    d = std::min(d, glm::length(a + s * ab - q));
  }
  return d;
}

struct Comparison {
  int covered = 0;  // pixels the reference covers
  int ties = 0;     // pixels that differ where a pixel centre lies on an edge
  int depth_ties = 0;  // pixels that differ where both faces are at one depth (coplanar)
  int wrong = 0;    // pixels that differ otherwise
  std::string first_wrong;
};

// Compares `got` with the reference buffer of the same scene.
Comparison compare(const ProjectedScene& scene, const VisibilityBuffer& want,
                   const VisibilityBuffer& got) {
  Comparison c;
  for (int y = 0; y < want.height; ++y)
    for (int x = 0; x < want.width; ++x) {
      const std::size_t i = want.index(x, y);
      const int a = want.triangle[i], b = got.triangle[i];
      c.covered += a >= 0;
      const int fa = a < 0 ? -1 : scene.triangles[a].face, fb = b < 0 ? -1 : scene.triangles[b].face;
      if (fa == fb) continue;
      const glm::dvec2 q(x + 0.5, y + 0.5);
      const bool tie = (a >= 0 && edge_distance(scene.triangles[a], q) < 1e-6) ||
                       (b >= 0 && edge_distance(scene.triangles[b], q) < 1e-6);
      bool depth_tie = false;
      if (a >= 0 && b >= 0) {
        const double za = scene.triangles[a].depth_at(q), zb = scene.triangles[b].depth_at(q);
        depth_tie = std::abs(za - zb) <= 1e-9 * (std::abs(za) + std::abs(zb));
      }
      if (tie) {
        ++c.ties;
      } else if (depth_tie) {
        ++c.depth_ties;
      } else if (++c.wrong == 1) {
        c.first_wrong = "pixel (" + std::to_string(x) + ", " + std::to_string(y) + "): face " +
                        std::to_string(fa) + " expected, " + std::to_string(fb) + " found";
      }
    }
  return c;
}

}  // namespace

// Test names show the solver's name.
void PrintTo(const HiddenSurfaceSolver& solver, std::ostream* os) {
  *os << solver.name;
}

namespace {

class EverySolver : public testing::TestWithParam<std::tuple<HiddenSurfaceSolver, int>> {};

TEST_P(EverySolver, NamesTheZBuffersFaceAtEveryPixelButTies) {
  const auto& [solver, scene_index] = GetParam();
  const RenderScene s = test::render_scenes()[scene_index];
  SCOPED_TRACE(s.name);
  SceneOptions options;
  options.line_queries = false;
  const ProjectedScene scene = project_scene(s.mesh, make_view(s.camera), options);
  SolverStats reference_stats, stats;
  const VisibilityBuffer want = solve_z_buffer(scene, reference_stats);
  const VisibilityBuffer got = solver.solve(scene, stats);
  EXPECT_EQ(stats.get("unresolved"), 0u) << "every cycle and penetration is split";
  ASSERT_EQ(got.width, want.width);
  ASSERT_EQ(got.height, want.height);
  const Comparison c = compare(scene, want, got);
  EXPECT_GT(c.covered, want.width * want.height / 20) << "the scene should fill the view";
  EXPECT_EQ(c.wrong, 0) << c.first_wrong;
  EXPECT_LE(c.ties, 2 + c.covered / 200) << "ties on shared edges should be rare";
  // Coplanar overlapping faces may go either way; elsewhere faces meet at a
  // depth only along their lines of intersection.
  if (s.name != "coplanar_squares") {
    EXPECT_LE(c.depth_ties, 2 + c.covered / 200);
  }
  // Where the faces agree, so do the depths.
  for (std::size_t i = 0; i < want.triangle.size(); ++i)
    if (want.triangle[i] >= 0 && want.triangle[i] == got.triangle[i]) {
      ASSERT_EQ(want.depth[i], got.depth[i]);
    }
}

std::string name_of(const testing::TestParamInfo<EverySolver::ParamType>& info) {
  std::string name = std::string(std::get<0>(info.param).name) + "_" +
                     test::render_scenes()[std::get<1>(info.param)].name;
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Scenes, EverySolver,
                         testing::Combine(testing::ValuesIn(hidden_surface_solvers().begin(),
                                                            hidden_surface_solvers().end()),
                                          testing::Range(0, int(test::render_scenes().size()))),
                         name_of);

TEST(ScanConvert, CoversEachPixelCentreOfASharedEdgeOnce) {
  // Given a fan of triangles around a point, with edges through pixel centres,
  const glm::dvec2 centre(8.5, 8.5);
  std::vector<int> count(16 * 16, 0);
  const PixelRect clip{0, 0, 16, 16};
  for (int k = 0; k < 8; ++k) {
    const double a0 = k * M_PI / 4, a1 = (k + 1) * M_PI / 4;
    const glm::dvec2 p0 = centre + 7.0 * glm::dvec2(std::cos(a0), std::sin(a0));
    const glm::dvec2 p1 = centre + 7.0 * glm::dvec2(std::cos(a1), std::sin(a1));
    // When each is scan-converted (half of them as polygons),
    auto add = [&](int row, int x0, int x1) {
      for (int x = x0; x < x1; ++x) ++count[row * 16 + x];
    };
    if (k % 2 == 0) {
      scan_convert_triangle(centre, p0, p1, clip, add);
    } else {
      const std::vector<glm::dvec2> polygon = {centre, p0, p1};
      scan_convert_polygon(polygon, clip, add);
    }
  }
  // Then no pixel is covered twice, and the centre pixel once.
  for (int c : count) EXPECT_LE(c, 1);
  EXPECT_EQ(count[8 * 16 + 8], 1);
}

TEST(ScanConvert, FollowsTheTopLeftRule) {
  // The square [1, 3]^2 has centres on all four edges: left and top are in.
  const std::vector<glm::dvec2> square = {{1.5, 1.5}, {3.5, 1.5}, {3.5, 3.5}, {1.5, 3.5}};
  std::vector<std::pair<int, int>> pixels;
  scan_convert_polygon(square, {0, 0, 8, 8}, [&](int row, int x0, int x1) {
    for (int x = x0; x < x1; ++x) pixels.emplace_back(x, row);
  });
  const std::vector<std::pair<int, int>> want = {{1, 1}, {2, 1}, {1, 2}, {2, 2}};
  EXPECT_EQ(pixels, want);
}

TEST(ScanConvert, PolygonsAndTrianglesGiveTheSamePixels) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-4.0, 36.0);
  for (int trial = 0; trial < 200; ++trial) {
    SCOPED_TRACE(trial);
    const std::vector<glm::dvec2> t = {{u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)}};
    // The triangle as a quad with a point inserted on an edge's midpoint
    // row-for-row gives the same runs when the point lies on a row centre;
    // here: the same triangle through both entry points.
    std::vector<int> a, b;
    const PixelRect clip{0, 0, 32, 32};
    scan_convert_triangle(t[0], t[1], t[2], clip, [&](int r, int x0, int x1) {
      a.insert(a.end(), {r, x0, x1});
    });
    thread_local std::vector<glm::dvec2> quad;
    quad = {t[0], t[1], t[2], t[2]};  // a repeated corner: a zero-length edge
    scan_convert_polygon(quad, clip, [&](int r, int x0, int x1) { b.insert(b.end(), {r, x0, x1}); });
    EXPECT_EQ(a, b);
  }
}

}  // namespace
}  // namespace sightline::visibility
