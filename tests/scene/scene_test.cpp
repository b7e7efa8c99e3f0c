// The scene model, scene files and composing: transforms as the README
// defines them, errors located by JSON path, and a scene drawn and rendered
// exactly as the same geometry merged by hand into one mesh.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/input_error.h"
#include "meshing/mesh_file.h"
#include "scene/compose.h"
#include "scene/gltf_file.h"
#include "scene/scene_file.h"
#include "visibility/appel.h"
#include "visibility/chain_polylines.h"
#include "visibility/edge_selection.h"
#include "visibility/framing.h"
#include "visibility/render.h"
#include "visibility/roberts.h"
#include "visibility/solvers.h"

namespace sightline::scene {
namespace {

const std::filesystem::path kScenes =
    std::filesystem::path(SIGHTLINE_SOURCE_DIR) / "examples/scenes";

Scene parse(const std::string& text) {
  return parse_scene_file(text, "test.json", kScenes);
}

std::string error_of(const std::string& text) {
  try {
    const Scene scene = parse(text);
    place(scene, "test.json");
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

glm::dvec3 moved(const PlacedObject& o, const glm::dvec3& p) {
  return glm::dvec3(o.to_world * glm::dvec4(p, 1.0));
}

void expect_near(const glm::dvec3& a, const glm::dvec3& b) {
  EXPECT_NEAR(a.x, b.x, 1e-12);
  EXPECT_NEAR(a.y, b.y, 1e-12);
  EXPECT_NEAR(a.z, b.z, 1e-12);
}

TEST(SceneFile, StepsApplyInOrderAndGroupsAfterTheirChildren) {
  const PlacedScene placed = place(parse(R"({"objects": [
      {"mesh": "box.off", "transform": [{"scale": 2}, {"translate": [1, 0, 0]}]},
      {"mesh": "box.off", "transform": [{"translate": [1, 0, 0]}, {"scale": 2}]},
      {"mesh": "box.off", "transform": [{"rotate": [0, 0, 1, 90]}]},
      {"transform": [{"translate": [0, 0, 5]}],
       "group": [{"mesh": "box.off", "transform": [{"scale": [1, 1, 3]}]}]},
      {"mesh": "box.off", "transform": [{"matrix": [1, 0, 0, 7, 0, 1, 0, 8, 0, 0, 1, 9, 0, 0, 0, 1]}]}
    ]})"));
  ASSERT_EQ(placed.objects.size(), 5u);
  expect_near(moved(placed.objects[0], {1, 0, 0}), {3, 0, 0});  // scaled, then moved
  expect_near(moved(placed.objects[1], {1, 0, 0}), {4, 0, 0});  // moved, then scaled
  expect_near(moved(placed.objects[2], {1, 0, 0}), {0, 1, 0});  // right-handed about +z
  expect_near(moved(placed.objects[3], {0, 0, 1}),
              {0, 0, 8});  // child's scale, then the group's move
  expect_near(moved(placed.objects[4], {1, 1, 1}), {8, 9, 10});  // row-major, column vectors
  // A file named five times is read once and shared.
  EXPECT_EQ(placed.meshes_read, 1u);
  EXPECT_EQ(placed.objects[0].mesh, placed.objects[4].mesh);
}

TEST(SceneFile, TheReadmeShowsTheExampleSceneAsItIs) {
  auto text = [](const std::filesystem::path& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string readme = text(std::filesystem::path(SIGHTLINE_SOURCE_DIR) / "README.md");
  const std::string example = text(kScenes / "composed.json");
  ASSERT_GT(example.size(), 500u);
  EXPECT_NE(readme.find("```json\n" + example + "```"), std::string::npos);
}

TEST(SceneFile, TheReadmeExampleReads) {
  const Scene scene = read_scene_file(kScenes / "composed.json");
  ASSERT_EQ(scene.objects.size(), 6u);
  EXPECT_EQ(scene.camera.size, glm::ivec2(1200, 800));
  EXPECT_EQ(*scene.camera.fov, 30.0);
  ASSERT_EQ(scene.lights.lights.size(), 2u);
  EXPECT_FALSE(scene.lights.lights[0].directional);
  EXPECT_TRUE(scene.lights.lights[1].directional);
  EXPECT_EQ(*scene.drawing.hidden_dashed, true);
  const PlacedScene placed = place(scene, "composed.json");
  ASSERT_EQ(placed.objects.size(), 7u);  // the group holds two
  const Composition c = compose(placed);
  EXPECT_EQ(c.world.layers, (std::vector<std::string>{"pen-2", "pen-3", "pen-4"}));
  EXPECT_EQ(c.world.polylines.size(), 1u);  // the spiral
  EXPECT_EQ(c.world.objects[1].name, "pot");
  EXPECT_EQ(c.world.objects[1].layer, 0);
  // The row's material reaches both of its boxes.
  ASSERT_TRUE(c.world.objects[5].material && c.world.objects[6].material);
  EXPECT_EQ(c.world.objects[6].material->k_d, glm::dvec3(0.9, 0.8, 0.4));
}

TEST(SceneFile, MaterialsScaleTheColourByTheirFactors) {
  const Scene scene = parse(
      R"({"objects": [{"teapot": {}, "material": {"color": [1, 0.5, 0.25], "ambient": 0.5, "diffuse": 2}}]})");
  EXPECT_EQ(scene.objects[0].material->k_a, glm::dvec3(0.5, 0.25, 0.125));
  EXPECT_EQ(scene.objects[0].material->k_d, glm::dvec3(2, 1, 0.5));
}

struct BadScene {
  const char* text;
  const char* message;
};

TEST(SceneFile, ErrorsNameTheJsonPathAndTheRule) {
  const BadScene cases[] = {
      {R"({"objects": [{"mesh": "box.off"}, {"teapot": {}, "transform": [{"scale": 2}, {"translate": [0, 0, 1]}, {"rotate": [0, 0, 1]}]}]})",
       "test.json: objects[1].transform[2].rotate: expected [ax, ay, az, degrees], got 3 numbers"},
      {R"({"objects": [{"mesh": "box.off", "materail": {}}]})",
       "test.json: objects[0].materail: unknown key; did you mean \"material\"?"},
      {R"({"objects": [{"teapot": {}}], "camra": {}})",
       "test.json: camra: unknown key; did you mean \"camera\"?"},
      {R"({"camera": {"fov": 180}, "objects": []})",
       "test.json: camera.fov = 180: the field of view must lie strictly between 0 and 180 "
       "degrees"},
      {R"({"objects": [{"mesh": "box.off", "transform": [{"scale": [1, 0, 1]}]}]})",
       "objects[0].transform[0].scale: a scale of 0 makes the transform singular"},
      {R"({"objects": [{"mesh": "box.off", "transform": [{"matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1, 1]}]}]})",
       "objects[0].transform[0].matrix: the last row must be 0 0 0 1"},
      {R"({"objects": [{"mesh": "box.off", "transform": [{"matrix": [1, 2, 3, 0, 2, 4, 6, 0, 0, 0, 1, 0, 0, 0, 0, 1]}]}]})",
       "objects[0].transform[0].matrix: the matrix is singular"},
      {R"({"objects": [{"name": "a", "group": [{"mesh": "missing.obj"}]}]})",
       "test.json: objects[0].group[0].mesh: "},
      {R"({"objects": [{"mesh": "box.off", "teapot": {}}]})",
       "objects[0]: the object has both mesh and teapot; an object holds one content"},
      {R"({"objects": [{"name": "x"}]})", "objects[0]: the object has no content"},
      {R"({"objects": [{"mesh": "floor.png"}]})", "objects[0].mesh: "},
      {R"({"objects": [{"teapot": {"grid": [0, 4]}}]})",
       "objects[0].teapot.grid[0] = 0: must be between 1 and 1024"},
      {R"({"objects": [{"terrain": {"size": 100}}]})",
       "test.json: objects[0].terrain: --size 100: diamond-square needs 2^k + 1 samples"},
      {R"({"objects": [{"terrain": {"size": 40000, "method": "noise"}}]})", "would take about"},
      {R"({"objects": [{"teapot": {}, "material": {"color": [1, -1, 0]}}]})",
       "objects[0].material.color: colour values must not be negative"},
      {R"({"lights": {"sun": [{"direction": [0, 0, 0]}]}, "objects": []})",
       "lights.sun[0].direction: the direction toward the light must not be zero"},
      {R"({"drawing": {"hidden": "dotted"}, "objects": []})",
       "drawing.hidden = \"dotted\": expected none or dashed"},
      {R"({"objects": [{"curves": {"type": "bspline", "points": [[0, 0]], "order": 3}}]})",
       "test.json: objects[0].curves: "},
      {R"({"objects": {}})", "test.json: objects is an object; expected a list"},
      {R"([1, 2])", "test.json: the scene is a list; expected an object"},
      {R"({"objects": [{"mesh": "box.off", "layer": ""}]})",
       "objects[0].layer: the layer name is empty"},
      {R"({"objects": [{"polylines": [[[0, 0, 0]]]}]})",
       "test.json: objects[0].polylines[0]: a polyline needs at least 2 points, got 1"},
      {R"({"objects": [{"polylines": [[[0, 0, 0], [1, 2, 3, 4]]]}]})",
       "objects[0].polylines[0][1]: expected [x, y, z] or [x, y], got 4 numbers"},
      {R"({"objects": [{"polylines": []}]})", "objects[0].polylines: the list holds no polylines"},
      {R"({"objects": [{"polylines": [[[0, 0, 0], [1, "a", 0]]]}]})", "objects[0].polylines[0][1]"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.text);
    EXPECT_NE(error_of(c.text).find(c.message), std::string::npos) << error_of(c.text);
  }
}

// --- a scene against the same geometry merged by hand ------------------------

// The scene's boxes, each moved by explicit formulas (not matrices), appended
// to `mesh` with the faces reversed where the move mirrors.
void append_by_hand(meshing::Polyhedron& mesh, const meshing::Polyhedron& box,
                    glm::dvec3 (*move)(const glm::dvec3&), bool mirrors) {
  const int first = static_cast<int>(mesh.n_vertices());
  for (auto v : box.vertices())
    mesh.set_normal(mesh.add_vertex(meshing::to_openmesh(move(meshing::to_glm(box.point(v))))),
                    meshing::kNoNormal);
  for (auto f : box.faces()) {
    std::vector<meshing::Polyhedron::VertexHandle> face;
    for (auto v : f.vertices()) face.push_back(mesh.vertex_handle(first + v.idx()));
    if (mirrors) std::reverse(face.begin(), face.end());
    mesh.add_face(face);
  }
}

constexpr const char* kBoxes = R"({"objects": [
  {"mesh": "floor.obj"},
  {"mesh": "box.off", "transform": [{"translate": [1.5, 0.5, 0]}], "layer": "a"},
  {"mesh": "box.off", "transform": [{"rotate": [0, 0, 1, 90]}, {"translate": [-1.5, 0, 0]}]},
  {"transform": [{"translate": [0, 2, 0]}], "layer": "b", "group": [
    {"mesh": "box.off", "transform": [{"scale": [-1, 1, 2]}, {"translate": [0.5, 0, 0]}]},
    {"mesh": "box.off", "transform": [{"matrix": [0.5, 0, 0, 0, 0, 1, 0, -2, 0, 0, 1, 0, 0, 0, 0, 1]}]}
  ]}
]})";

meshing::Polyhedron boxes_by_hand() {
  meshing::Polyhedron mesh = meshing::read_mesh(kScenes / "floor.obj");
  const meshing::Polyhedron box = meshing::read_mesh(kScenes / "box.off");
  append_by_hand(
      mesh, box, [](const glm::dvec3& p) { return p + glm::dvec3(1.5, 0.5, 0); }, false);
  append_by_hand(
      mesh, box, [](const glm::dvec3& p) { return glm::dvec3(-p.y - 1.5, p.x, p.z); }, false);
  append_by_hand(
      mesh, box, [](const glm::dvec3& p) { return glm::dvec3(-p.x + 0.5, p.y + 2, 2 * p.z); },
      true);
  append_by_hand(
      mesh, box, [](const glm::dvec3& p) { return glm::dvec3(0.5 * p.x, p.y, p.z); }, false);
  return mesh;
}

// The drawing's pieces chained as for the SVG, split into segments, each
// oriented and sorted, so that two drawings compare by geometry.
std::vector<std::array<double, 4>> segments(const std::vector<visibility::LinePiece>& pieces) {
  std::vector<visibility::LinePiece> plain = pieces;
  for (auto& p : plain) p.layer = -1;
  std::vector<std::array<double, 4>> out;
  for (const auto& line : visibility::chain_polylines(plain))
    for (std::size_t i = 1; i < line.points.size(); ++i) {
      glm::dvec2 a = line.points[i - 1], b = line.points[i];
      if (b.x < a.x || (b.x == a.x && b.y < a.y)) std::swap(a, b);
      out.push_back({a.x, a.y, b.x, b.y});
    }
  std::sort(out.begin(), out.end());
  return out;
}

// Every segment of one drawing matches one of the other within 1e-6 px
// (matched as sets: rounding may reorder segments that share an end).
void expect_same_segments(const std::vector<visibility::LinePiece>& got,
                          const std::vector<visibility::LinePiece>& want) {
  const auto a = segments(got), b = segments(want);
  ASSERT_EQ(a.size(), b.size());
  std::vector<char> used(b.size(), 0);
  for (std::size_t i = 0; i < a.size(); ++i) {
    bool found = false;
    for (std::size_t j = 0; j < b.size() && !found; ++j) {
      if (used[j]) continue;
      bool near = true;
      for (int k = 0; k < 4; ++k) near = near && std::abs(a[i][k] - b[j][k]) <= 1e-6;
      if (near) {
        used[j] = 1;
        found = true;
      }
    }
    ASSERT_TRUE(found) << "segment " << a[i][0] << "," << a[i][1] << " " << a[i][2] << ","
                       << a[i][3] << " has no match";
  }
}

visibility::View boxes_view() {
  visibility::Camera camera;
  camera.eye = {5, -7, 5};
  camera.target = {0, 1, 0.5};
  camera.width = 640;
  camera.height = 480;
  return visibility::make_view(camera);
}

TEST(Compose, AHiddenLineDrawingEqualsTheMeshMergedByHand) {
  // Given boxes moved, rotated, mirrored and matrix-scaled in nested groups,
  const Composition c = compose(place(parse(kBoxes)));
  const meshing::Polyhedron merged = boxes_by_hand();
  ASSERT_EQ(c.world.mesh->n_faces(), merged.n_faces());
  const visibility::View view = boxes_view();
  visibility::HlrOptions options;
  options.keep_hidden = true;
  for (const bool all : {false, true}) {
    options.edges.all_edges = all;
    // When both are drawn by Appel's and by Roberts' algorithm,
    const auto appel = visibility::draw_appel(c.world, view, options);
    const auto appel_merged = visibility::draw_appel(merged, view, options);
    const auto roberts = visibility::draw_roberts(c.world, view, options);
    const auto roberts_merged = visibility::draw_roberts(merged, view, options);
    // Then the drawings are the same, segment by segment.
    EXPECT_GT(appel.visible.size(), 20u);
    expect_same_segments(appel.visible, appel_merged.visible);
    expect_same_segments(appel.hidden, appel_merged.hidden);
    expect_same_segments(roberts.visible, roberts_merged.visible);
    expect_same_segments(roberts.hidden, roberts_merged.hidden);
  }
}

TEST(Compose, LinesLieOnTheirObjectsLayers) {
  const Composition c = compose(place(parse(kBoxes)));
  ASSERT_EQ(c.world.layers, (std::vector<std::string>{"a", "b"}));
  const auto drawing = visibility::draw_appel(c.world, boxes_view());
  EXPECT_EQ(drawing.layers, c.world.layers);
  // Every piece is on the layer of the object whose edge it is: the box moved
  // to x = 1.5 is "a", the group at y = 2 (and its box at y = 0 by its
  // matrix) "b", the floor and the rotated box none.
  int counted[3] = {0, 0, 0};
  for (const auto& p : drawing.visible) ++counted[p.layer + 1];
  EXPECT_GT(counted[0], 0);
  EXPECT_GT(counted[1], 0);
  EXPECT_GT(counted[2], 0);
  const auto facing = visibility::face_facing(*c.world.mesh, boxes_view());
  for (const auto& s : visibility::world_lines(c.world, facing)) {
    const int object = visibility::object_of_face(c.world, s.face0 >= 0 ? s.face0 : s.face1);
    const int want = object == 1 ? 0 : (object == 3 || object == 4) ? 1 : -1;
    ASSERT_EQ(s.layer, want) << "object " << object;
  }
}

// A polyline object behind the unit box (x, y in [-0.5, 0.5], z in [0, 1]),
// seen orthographically along +y at 100 pixels a unit: its part with |x| <
// 0.5 is hidden, the rest visible; moved by its transform.
TEST(Compose, PolylinesAreDrawnWithTheirHiddenPartsRemoved) {
  const Composition c = compose(place(parse(R"({"objects": [
    {"mesh": "box.off"},
    {"polylines": [[[-1.5, 0, 0.5], [0, 0, 0.5], [1.5, 0, 0.5]]], "layer": "data",
     "transform": [{"translate": [0, 3, 0]}]}]})")));
  ASSERT_EQ(c.world.polylines.size(), 1u);
  EXPECT_EQ(c.world.polylines[0].points[1], glm::dvec3(0, 3, 0.5));
  visibility::Camera camera;
  camera.eye = {0, -10, 0.5};
  camera.target = {0, 0, 0.5};
  camera.projection = visibility::Projection::orthographic;
  camera.ortho_height = 4.0;
  camera.width = camera.height = 400;
  visibility::HlrOptions options;
  options.keep_hidden = true;
  const auto drawing = visibility::draw_appel(c.world, visibility::make_view(camera), options);
  double visible = 0.0, hidden = 0.0;
  for (const auto& p : drawing.visible)
    if (p.kind == visibility::EdgeKind::curve) visible += glm::length(p.b - p.a);
  for (const auto& p : drawing.hidden)
    if (p.kind == visibility::EdgeKind::curve) hidden += glm::length(p.b - p.a);
  EXPECT_NEAR(visible, 200.0, 1e-9);
  EXPECT_NEAR(hidden, 100.0, 1e-9);
}

// A curve object is sampled for the view: within kCurveTolerancePx of the
// exact circle in the image, and more finely when the camera comes nearer.
TEST(Compose, CurvesAreSampledWithinATenthOfAPixelOfTheImage) {
  const Scene scene = parse(R"({"objects": [{"curves": {"type": "bspline", "order": 3,
    "knots": [0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4],
    "points": [[1, 0], [1, 1], [0, 1], [-1, 1], [-1, 0], [-1, -1], [0, -1], [1, -1], [1, 0]],
    "weights": [1, 0.70710678118654752, 1, 0.70710678118654752, 1, 0.70710678118654752, 1,
                0.70710678118654752, 1]},
    "transform": [{"scale": 2}, {"rotate": [1, 0, 0, 30]}]}]})");
  const PlacedScene placed = place(scene);
  std::size_t points[2] = {0, 0};
  for (int near = 0; near < 2; ++near) {
    visibility::Camera camera;
    camera.eye = near ? glm::dvec3(0, -6, 3) : glm::dvec3(0, -60, 30);
    camera.target = {0, 0, 0};
    camera.fov = 30.0;
    camera.width = camera.height = 800;
    const visibility::View view = visibility::make_view(camera);
    const Composition c = compose(placed, &view);
    ASSERT_EQ(c.world.polylines.size(), 1u);
    const auto& line = c.world.polylines[0].points;
    points[near] = line.size();
    // Every point of the exact circle (radius 2, tilted 30 degrees about x)
    // lies within the tolerance of the drawn polyline in the image.
    auto image = [&](const glm::dvec3& p) { return glm::dvec2(view.to_image(view.to_view(p))); };
    std::vector<glm::dvec2> drawn;
    for (const auto& p : line) drawn.push_back(image(p));
    double worst = 0.0;
    for (int k = 0; k < 2000; ++k) {
      const double a = 2.0 * M_PI * k / 2000;
      const double y = 2.0 * std::sin(a);
      const glm::dvec3 p(2.0 * std::cos(a), y * std::cos(M_PI / 6), y * std::sin(M_PI / 6));
      const glm::dvec2 q = image(p);
      double best = INFINITY;
      for (std::size_t i = 1; i < drawn.size(); ++i) {
        const glm::dvec2 d = drawn[i] - drawn[i - 1];
        const double t = std::clamp(glm::dot(q - drawn[i - 1], d) / glm::dot(d, d), 0.0, 1.0);
        best = std::min(best, glm::length(drawn[i - 1] + t * d - q));
      }
      worst = std::max(worst, best);
    }
    EXPECT_LE(worst, kCurveTolerancePx) << (near ? "near" : "far");
  }
  EXPECT_GT(points[1], points[0]);
}

// Given two teapots asking for 0.5 pixels, one near the eye and one ten
// times farther,
// Then placing without a view takes the uniform grid (the same mesh for
// both), and placing for the view tessellates each for its distance: the
// near one finer.
TEST(Compose, TessellationToAToleranceInPixelsFollowsTheDistanceFromTheEye) {
  const Scene scene = parse(R"({"objects": [
    {"teapot": {"tol-px": 0.5}},
    {"teapot": {"tol-px": 0.5}, "transform": [{"translate": [0, 60, 0]}]}]})");
  EXPECT_TRUE(needs_view(scene));
  EXPECT_FALSE(needs_view(parse(R"({"objects": [{"teapot": {"tol": 0.01}}]})")));
  const PlacedScene framing = place(scene);
  EXPECT_EQ(framing.objects[0].mesh, framing.objects[1].mesh);
  EXPECT_EQ(framing.objects[0].mesh->n_faces(), 32u * 64u);
  visibility::Camera camera;
  camera.eye = {0, -6, 2};
  camera.target = {0, 0, 1};
  camera.fov = 40.0;
  const visibility::View view = visibility::make_view(camera);
  const PlacedScene placed = place(scene, "test.json", &view);
  const auto near = placed.objects[0].mesh->n_faces(), far = placed.objects[1].mesh->n_faces();
  EXPECT_GT(near, 4 * far);
  EXPECT_GT(far, 100u);
}

TEST(Compose, AMirroredBoxStaysOutwardAndClosed) {
  const Composition c = compose(place(parse(
      R"({"objects": [{"mesh": "box.off", "transform": [{"scale": [-1, 2, 1]}, {"rotate": [1, 1, 0, 37]}]}]})")));
  const meshing::Polyhedron& mesh = *c.world.mesh;
  glm::dvec3 centre(0.0);
  for (auto v : mesh.vertices()) centre += meshing::to_glm(mesh.point(v)) / 8.0;
  double volume = 0.0;
  for (auto f : mesh.faces()) {
    glm::dvec3 at;
    const glm::dvec3 n = visibility::face_normal(mesh, f, &at);
    EXPECT_GT(glm::dot(n, at - centre), 0.0);  // counter-clockwise seen from outside
    volume += glm::dot(at, n) / 6.0;           // divergence theorem (n is twice the area)
  }
  EXPECT_NEAR(volume, 2.0, 1e-9);  // |det| of the transform times the unit box
}

// The pieces that cross the image rectangle (Liang-Barsky clipping).
std::vector<visibility::LinePiece> in_image(const std::vector<visibility::LinePiece>& pieces,
                                            const visibility::View& view) {
  std::vector<visibility::LinePiece> out;
  for (const auto& p : pieces) {
    const glm::dvec2 d = p.b - p.a;
    double t0 = 0.0, t1 = 1.0;
    const double q[4][2] = {{-d.x, p.a.x},
                            {d.x, view.camera.width - p.a.x},
                            {-d.y, p.a.y},
                            {d.y, view.camera.height - p.a.y}};
    bool inside = true;
    for (const auto& [pk, qk] : q) {
      if (pk == 0.0) {
        inside = inside && qk >= 0.0;
      } else if (pk < 0.0) {
        t0 = std::max(t0, qk / pk);
      } else {
        t1 = std::min(t1, qk / pk);
      }
    }
    if (inside && t0 <= t1) out.push_back(p);
  }
  return out;
}

TEST(Compose, ObjectsOutsideTheViewAreCulledWithoutChangingTheDrawing) {
  // Given the boxes and, far to the side, a group of teapots,
  const Scene scene = parse(R"({"objects": [
    {"mesh": "floor.obj"}, {"mesh": "box.off"},
    {"transform": [{"translate": [400, 0, 0]}], "group": [{"teapot": {}}, {"teapot": {}, "transform": [{"translate": [0, 5, 0]}]}]},
    {"mesh": "box.off", "transform": [{"translate": [0, 0, -50]}]}
  ]})");
  const PlacedScene placed = place(scene);
  const visibility::View view = boxes_view();
  // When composed for the view,
  const Composition culled = compose(placed, &view);
  const Composition whole = compose(placed);
  // Then the teapots (a whole group) and the box below the floor's view are left out,
  EXPECT_EQ(culled.objects, 5u);
  EXPECT_EQ(culled.objects_culled, 3u);
  EXPECT_EQ(whole.objects_culled, 0u);
  EXPECT_LT(culled.world.mesh->n_faces(), whole.world.mesh->n_faces());
  // and the drawing is the same within the image (the whole world's has the
  // teapots' lines beyond its edges too).
  visibility::HlrOptions options;
  options.keep_hidden = true;
  const auto a = visibility::draw_appel(culled.world, view, options);
  const auto b = visibility::draw_appel(whole.world, view, options);
  EXPECT_EQ(a.visible.size(), in_image(a.visible, view).size());
  expect_same_segments(a.visible, in_image(b.visible, view));
  expect_same_segments(a.hidden, in_image(b.hidden, view));
}

TEST(Compose, ARenderingEqualsTheMeshMergedByHand) {
  const Composition c = compose(place(parse(kBoxes)));
  const meshing::Polyhedron merged = boxes_by_hand();
  const visibility::View view = boxes_view();
  for (const auto& solver : visibility::hidden_surface_solvers()) {
    SCOPED_TRACE(std::string(solver.name));
    // (Flat shading: the vertex normals of the scene's non-uniformly scaled
    // boxes follow the inverse transpose; the merged mesh has none.)
    visibility::ShadingOptions flat;
    flat.model = visibility::ShadingModel::flat;
    const auto a = visibility::render(c.world, view, solver, flat);
    const auto b = visibility::render(merged, view, solver, flat);
    int differing = 0;
    for (int y = 0; y < a.image.height; ++y)
      for (int x = 0; x < a.image.width; ++x)
        for (int ch = 0; ch < 3; ++ch)
          differing += std::abs(a.image.at(x, y, ch) - b.image.at(x, y, ch)) > 1e-4f;
    EXPECT_LE(differing, 3 * 20);  // ties along shared edges, at most a few pixels
  }
}

TEST(Compose, NormalsFollowTheInverseTranspose) {
  // Given a surface of revolution (exact normals) scaled unevenly and sheared,
  const char* text =
      R"({"objects": [{"surface": {"type": "revolution", "profile": {"type": "bspline",
      "points": [[0.5, 0], [0.8, 0.5], [0.3, 1]]}}, "transform": [{"scale": [1, 2, 3]},
      {"matrix": [1, 0.5, 0, 0, 0, 1, 0, 0, 0, 0.3, 1, 0, 0, 0, 0, 1]}]}]})";
  const PlacedScene placed = place(parse(text));
  const Composition c = compose(placed);
  const meshing::Polyhedron& own = *placed.objects[0].mesh;
  const meshing::Polyhedron& world = *c.world.mesh;
  ASSERT_EQ(own.n_vertices(), world.n_vertices());
  // Then each world normal is perpendicular to the moved surface as the
  // object's normal is to its own: n' . (M e) = n . e / |M^-T n| for every
  // edge e from the vertex.
  std::size_t checked = 0;
  for (auto v : own.vertices()) {
    const glm::dvec3 n = meshing::to_glm(own.normal(v));
    const glm::dvec3 n2 = meshing::to_glm(world.normal(world.vertex_handle(v.idx())));
    if (glm::length(n) == 0.0) continue;
    for (auto w : v.vertices()) {
      const glm::dvec3 e = meshing::to_glm(own.point(w) - own.point(v));
      const glm::dvec3 e2 = meshing::to_glm(world.point(world.vertex_handle(w.idx())) -
                                            world.point(world.vertex_handle(v.idx())));
      const double scale = glm::dot(n2, e2) / (glm::dot(n, e) + 1e-300);
      if (std::abs(glm::dot(n, e)) > 1e-3 * glm::length(e)) {
        EXPECT_NEAR(
            scale * glm::length(
                        glm::transpose(glm::inverse(glm::dmat3(placed.objects[0].to_world))) * n),
            1.0, 1e-9);
        ++checked;
      } else {
        EXPECT_NEAR(glm::dot(n2, e2), 0.0, 1e-9 * glm::length(e2));
      }
    }
    EXPECT_NEAR(glm::length(n2), 1.0, 1e-12);
  }
  EXPECT_GT(checked, 10u);
}

TEST(Compose, EachObjectIsShadedWithItsOwnMaterial) {
  // Given two boxes of two colours under ambient light alone,
  const Composition c = compose(place(parse(R"({"objects": [
    {"mesh": "box.off", "material": {"color": [1, 0, 0]}},
    {"mesh": "box.off", "transform": [{"translate": [1.5, 0, 0]}]}]})")));
  visibility::ShadingOptions shading;
  shading.ambient = glm::dvec3(1.0);
  shading.material.k_a = glm::dvec3(0.0, 0.0, 0.5);
  visibility::Light dark;
  dark.intensity = glm::dvec3(0.0);
  shading.lights = {dark};
  visibility::Camera camera;
  camera.eye = {0.75, -6, 3};
  camera.target = {0.75, 0, 0.5};
  const auto r = visibility::render(c.world, visibility::make_view(camera),
                                    visibility::hidden_surface_solvers()[0], shading);
  // Then every pixel shows k_a of its face's object: red, or the options' blue.
  int red = 0, blue = 0;
  for (int y = 0; y < r.image.height; ++y)
    for (int x = 0; x < r.image.width; ++x) {
      const int k = r.buffer.triangle[r.buffer.index(x, y)];
      if (k < 0) continue;
      const int object = visibility::object_of_face(c.world, r.scene.triangles[k].face);
      const glm::dvec3 want = object == 0 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 0, 0.5);
      (object == 0 ? red : blue)++;
      for (int ch = 0; ch < 3; ++ch) ASSERT_NEAR(r.image.at(x, y, ch), want[ch], 1e-6);
    }
  EXPECT_GT(red, 1000);
  EXPECT_GT(blue, 1000);
}

// --- glTF ---------------------------------------------------------------------

const std::filesystem::path kGltf = std::filesystem::path(SIGHTLINE_TEST_DATA) / "gltf";

// The unit cube of tests/data/gltf/make_gltf.py, its points moved by `move`.
void add_cube(meshing::Polyhedron& mesh, glm::dvec3 (*move)(const glm::dvec3&)) {
  const glm::dvec3 p[8] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                           {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const int quads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                           {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  std::vector<meshing::Polyhedron::VertexHandle> v;
  for (const auto& q : p) {
    v.push_back(mesh.add_vertex(meshing::to_openmesh(move(q))));
    mesh.set_normal(v.back(), meshing::kNoNormal);
  }
  for (const auto& q : quads) {
    mesh.add_face({v[q[0]], v[q[1]], v[q[2]]});
    mesh.add_face({v[q[0]], v[q[2]], v[q[3]]});
  }
}

TEST(Gltf, NodesPlaceTheirMeshesWithYUpTurnedToZUp) {
  // Given the model's two cube nodes (one turned about y and moved, one
  // scaled), moved by hand: glTF's (x, y, z) is sightline's (x, -z, y);
  meshing::Polyhedron by_hand;
  add_cube(by_hand, [](const glm::dvec3& q) {
    const glm::dvec3 g(q.z + 2, q.y, -q.x);  // turned 90 degrees about y, then moved
    return glm::dvec3(g.x, -g.z, g.y);
  });
  add_cube(by_hand, [](const glm::dvec3& q) {
    const glm::dvec3 g(0.5 * q.x - 2, 0.5 * q.y, 0.5 * q.z);
    return glm::dvec3(g.x, -g.z, g.y);
  });
  const visibility::View view = boxes_view();
  visibility::HlrOptions options;
  options.keep_hidden = true;
  options.edges.all_edges = true;
  const auto want = visibility::draw_appel(by_hand, view, options);
  // then the .gltf, the .gltf with an external buffer and the .glb give it.
  for (const char* file : {"cubes.gltf", "cubes_external.gltf", "cubes.glb"}) {
    SCOPED_TRACE(file);
    const Scene scene = read_gltf(kGltf / file);
    const PlacedScene placed = place(scene);
    ASSERT_EQ(placed.objects.size(), 2u);
    EXPECT_EQ(placed.objects[0].mesh, placed.objects[1].mesh);  // one mesh, two instances
    const Composition c = compose(placed);
    ASSERT_EQ(c.world.mesh->n_faces(), 24u);
    const auto got = visibility::draw_appel(c.world, view, options);
    EXPECT_GT(got.visible.size(), 10u);
    expect_same_segments(got.visible, want.visible);
    expect_same_segments(got.hidden, want.hidden);
    // Each primitive's base colour is its material.
    ASSERT_TRUE(c.world.objects[0].material);
    EXPECT_NEAR(c.world.objects[0].material->k_d.x, 0.8, 1e-9);
    EXPECT_NEAR(c.world.objects[0].material->k_d.y, 0.1, 1e-9);
  }
}

TEST(Gltf, TheFirstCameraLooksAsItDidInTheModel) {
  const Scene scene = read_gltf(kGltf / "cubes.glb");
  // At glTF (0, 1, 8), looking down glTF's -z with +y up: sightline's
  // (0, -8, 1), looking along +y with +z up.
  ASSERT_TRUE(scene.camera.eye && scene.camera.target && scene.camera.up);
  expect_near(*scene.camera.eye, {0, -8, 1});
  expect_near(glm::normalize(*scene.camera.target - *scene.camera.eye), {0, 1, 0});
  expect_near(*scene.camera.up, {0, 0, 1});
  EXPECT_NEAR(*scene.camera.fov, glm::degrees(0.6), 1e-9);
  EXPECT_EQ(scene.camera.size, glm::ivec2(800, 533));  // aspect ratio 1.5
}

TEST(Gltf, AModelIsAnObjectOfAScene) {
  const Scene scene = parse_scene_file(
      R"({"objects": [{"gltf": "cubes.glb", "transform": [{"translate": [0, 0, 10]}], "layer": "robot"}]})",
      "test.json", kGltf);
  const PlacedScene placed = place(scene, "test.json");
  ASSERT_EQ(placed.objects.size(), 2u);
  EXPECT_EQ(*placed.objects[1].layer, "robot");
  // The small cube's corner (1, 1, 1) in glTF: (-1.5, -0.5, 0.5), then up by 10.
  expect_near(moved(placed.objects[1], {1, 1, 1}), {-1.5, -0.5, 10.5});
  // A model named twice is read once: both instances share its mesh.
  const PlacedScene twice = place(parse_scene_file(
      R"({"objects": [{"gltf": "cubes.glb"}, {"gltf": "cubes.glb", "transform": [{"translate": [9, 0, 0]}]}]})",
      "test.json", kGltf));
  ASSERT_EQ(twice.objects.size(), 4u);
  EXPECT_EQ(twice.objects[0].mesh, twice.objects[2].mesh);
  EXPECT_NE(error_of(R"({"objects": [{"gltf": "nowhere.glb"}]})").find("objects[0].gltf: "),
            std::string::npos);
}

}  // namespace
}  // namespace sightline::scene
