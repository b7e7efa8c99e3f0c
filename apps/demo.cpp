// sightline demo [--out DIR]: the gallery. Writes each built-in example curve
// file and its plots (SVG and PNG) into DIR, through the same reader and
// plotter as `sightline plot`, hidden-line drawings of the teapot and of
// boxes on a floor through the same code as `sightline hlr`, the fractals
// through the same generators as `sightline fractal`, and shaded images
// through the same pipeline as `sightline render`.
#include <filesystem>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "apps/commands.h"
#include "apps/demo_scenes.h"
#include "apps/help.h"
#include "apps/plot.h"
#include "core/atomic_write.h"
#include "core/input_error.h"
#include "curves/sampling.h"
#include "fractals/clouds.h"
#include "fractals/escape_time.h"
#include "fractals/fbm_noise.h"
#include "fractals/fractal_tree.h"
#include "fractals/ifs.h"
#include "fractals/inverse_iteration.h"
#include "fractals/koch.h"
#include "fractals/midpoint_displacement.h"
#include "fractals/point_density.h"
#include "fractals/sierpinski.h"
#include "meshing/bezier_patch_file.h"
#include "meshing/heightfield.h"
#include "meshing/mesh_file.h"
#include "meshing/raster.h"
#include "meshing/teapot.h"
#include "meshing/tessellate_surface.h"
#include "scene/compose.h"
#include "scene/curve_file.h"
#include "scene/scene_file.h"
#include "visibility/appel.h"
#include "visibility/figure_file.h"
#include "visibility/framing.h"
#include "visibility/line_drawing_file.h"
#include "visibility/plane_figure.h"
#include "visibility/render.h"
#include "visibility/roberts.h"

namespace sightline::apps {

namespace {

struct Example {
  const char* name;
  const char* title;
  bool basis;
  bool levels;
  const char* json;
};

const Example kExamples[] = {
    {"bezier", "A cubic Bezier curve and its Bernstein blending functions", true, false, R"json({
  "type": "bezier", "name": "cubic Bezier",
  "points": [[0, 0], [1, 2.2], [3, 2.6], [4, 0.4]]
})json"},
    {"knot_kinds", "One control polygon, three knot vectors (order 4)", false, false, R"json([
  {"type": "bspline", "name": "open (clamped)", "order": 4, "knots": "open",
   "points": [[0, 0], [1, 2], [2.5, 2.4], [3.5, 0.2], [5, 0.4], [6, 2.4], [7, 1.6]]},
  {"type": "bspline", "name": "periodic (uniform)", "order": 4, "knots": "periodic",
   "points": [[0, 0], [1, 2], [2.5, 2.4], [3.5, 0.2], [5, 0.4], [6, 2.4], [7, 1.6]]},
  {"type": "bspline", "name": "non-uniform", "order": 4,
   "knots": [0, 0, 0, 0, 0.5, 0.6, 2.5, 4, 4, 4, 4],
   "points": [[0, 0], [1, 2], [2.5, 2.4], [3.5, 0.2], [5, 0.4], [6, 2.4], [7, 1.6]]}
])json"},
    {"periodic_basis", "Order 3, periodic knots {0, ..., 6}: every level of Cox-de Boor", true,
     true,
     R"json({
  "type": "bspline", "name": "periodic quadratic", "order": 3, "knots": "periodic",
  "points": [[0, 0], [1, 2], [3, 2], [4, 0]]
})json"},
    {"open_basis", "Order 4 (cubic), open knots: the curve ends at its end points", true, false,
     R"json({
  "type": "bspline", "name": "open cubic", "degree": 3, "knots": "open",
  "points": [[0, 0], [0.5, 1.8], [2, 2.4], [3, 0.6], [4.5, 0.2], [5.5, 1.8], [7, 2]]
})json"},
    {"nurbs_circle", "A rational quadratic B-spline (NURBS) that is an exact circle", false, false,
     R"json({
  "type": "bspline", "name": "NURBS circle", "order": 3,
  "knots": [0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4],
  "points": [[1, 0], [1, 1], [0, 1], [-1, 1], [-1, 0], [-1, -1], [0, -1], [1, -1], [1, 0]],
  "weights": [1, 0.70710678118654752, 1, 0.70710678118654752, 1, 0.70710678118654752, 1,
              0.70710678118654752, 1]
})json"},
    {"interpolation", "Interpolation (through the points) vs approximation (near them)", false,
     false, R"json([
  {"type": "catmull-rom", "name": "Catmull-Rom",
   "points": [[0, 0], [1, 1.6], [2.2, 1.9], [3, 0.4], [4.2, 0.1], [5, 1.5], [6.2, 2]]},
  {"type": "interpolating", "name": "C2 cubic interpolation",
   "points": [[0, 0], [1, 1.6], [2.2, 1.9], [3, 0.4], [4.2, 0.1], [5, 1.5], [6.2, 2]]},
  {"type": "bspline", "name": "cubic B-spline", "order": 4, "knots": "open",
   "points": [[0, 0], [1, 1.6], [2.2, 1.9], [3, 0.4], [4.2, 0.1], [5, 1.5], [6.2, 2]]}
])json"},
};

// The teapot's patches as iso-parameter lines seen from the front (x, z),
// one colour per part: the surfaces before any hidden-line removal.
visibility::Figure teapot_figure() {
  const auto patches = meshing::teapot();
  const struct {
    const char* name;
    int first, last;
  } parts[] = {{"rim", 0, 3},     {"body", 4, 11}, {"handle", 12, 15},
               {"spout", 16, 19}, {"lid", 20, 27}, {"bottom", 28, 31}};
  std::vector<visibility::PlotCurve> curves;
  for (const auto& part : parts) {
    visibility::PlotCurve plot;
    plot.name = part.name;
    for (int p = part.first; p <= part.last; ++p) {
      for (int k = 0; k <= 4; ++k) {
        for (const auto& iso : {patches[p].iso_u(k / 4.0), patches[p].iso_v(k / 4.0)}) {
          std::vector<glm::dvec2> line;
          for (const auto& s : curves::sample_adaptive(iso, 2e-3))
            line.push_back({s.point.x, s.point.z});
          plot.extra_polylines.push_back(std::move(line));
        }
      }
    }
    curves.push_back(std::move(plot));
  }
  visibility::PlotOptions options;
  options.title =
      "The Utah teapot: 32 bicubic patches, iso-parameter lines (front view, all lines)";
  options.convex_hull = options.control_polygon = options.knots = false;
  options.y_label = "z";
  return visibility::plot_curves(curves, options);
}

// Three boxes on a floor, for Roberts' algorithm (convex solids only).
constexpr const char* kBoxesObj = R"obj(# three boxes on a floor
v -4 -4 0
v 4 -4 0
v 4 4 0
v -4 4 0
f 1 2 3 4
v -2.5 -2 0
v -0.5 -2 0
v -0.5 0 0
v -2.5 0 0
v -2.5 -2 2
v -0.5 -2 2
v -0.5 0 2
v -2.5 0 2
f 5 8 7 6
f 9 10 11 12
f 5 6 10 9
f 6 7 11 10
f 7 8 12 11
f 8 5 9 12
v 0.5 -1 0
v 2.5 -1 0
v 2.5 1 0
v 0.5 1 0
v 0.5 -1 1
v 2.5 -1 1
v 2.5 1 1
v 0.5 1 1
f 13 16 15 14
f 17 18 19 20
f 13 14 18 17
f 14 15 19 18
f 15 16 20 19
f 16 13 17 20
v -1.5 1 0
v 0 1 0
v 0 2.5 0
v -1.5 2.5 0
v -1.5 1 3.5
v 0 1 3.5
v 0 2.5 3.5
v -1.5 2.5 3.5
f 21 24 23 22
f 25 26 27 28
f 21 22 26 25
f 22 23 27 26
f 23 24 28 27
f 24 21 25 28
)obj";

// The hidden-line drawings: the teapot's feature lines with the hidden ones
// dashed (Appel), its haloed wireframe, and the boxes by Roberts' algorithm.
void write_hidden_line_gallery(const std::filesystem::path& dir) {
  visibility::Camera camera;
  camera.eye = {7.5, -10.0, 6.5};
  camera.target = {0.2, 0.0, 1.35};
  camera.fov = 24.0;
  camera.width = 960;
  camera.height = 640;
  const visibility::View view = visibility::make_view(camera);
  auto both = [&](const visibility::LineDrawing& drawing, const std::string& name,
                  const visibility::LineOutputOptions& output) {
    visibility::write_line_drawing(drawing, dir / (name + ".svg"), output);
    visibility::write_line_drawing(drawing, dir / (name + ".png"), output);
  };
  meshing::TessellationOptions fine;
  fine.grid_u = fine.grid_v = 16;
  visibility::HlrOptions feature;
  feature.keep_hidden = true;
  both(visibility::draw_appel(meshing::tessellate(meshing::teapot(), fine), view, feature),
       "teapot_hidden_lines", {});
  meshing::TessellationOptions coarse;
  coarse.grid_u = coarse.grid_v = 6;
  visibility::HlrOptions all;
  all.edges.all_edges = true;
  visibility::LineOutputOptions halo;
  halo.halo = 3.0;
  both(visibility::draw_appel(meshing::tessellate(meshing::teapot(), coarse), view, all),
       "teapot_haloed_wireframe", halo);
  core::atomic_write_text(dir / "boxes.obj", kBoxesObj);
  const auto boxes = meshing::mesh_from_bytes(kBoxesObj, meshing::MeshFormat::obj, "boxes.obj");
  visibility::Camera box_camera = camera;
  box_camera.eye = {9.0, -11.0, 8.0};
  box_camera.target = {0.0, 0.0, 1.0};
  box_camera.fov = 40.0;
  visibility::HlrOptions roberts;
  roberts.keep_hidden = true;
  both(visibility::draw_roberts(boxes, visibility::make_view(box_camera), roberts), "boxes_roberts",
       {});
}

// The fractals: terrain, the tree and the Sierpinski tetrahedron as hidden-line
// drawings (Appel); the escape-time sets, inverse iteration, clouds and the
// fern as images; the gasket and the snowflake as figures.
void write_fractal_gallery(const std::filesystem::path& dir) {
  auto both = [&](const visibility::LineDrawing& drawing, const std::string& name) {
    visibility::write_line_drawing(drawing, dir / (name + ".svg"), {});
    visibility::write_line_drawing(drawing, dir / (name + ".png"), {});
  };
  // Diamond-square terrain, 65 x 65 quads, every grid line with hidden lines removed.
  const auto heights = fractals::diamond_square(6, {0.75, 0.6, 7});
  meshing::write_heightfield(fractals::diamond_square(9, {0.75, 0.6, 7}),
                             dir / "terrain_heightfield.png");
  meshing::HeightfieldMeshOptions grid;
  grid.quads = true;
  const auto terrain = meshing::heightfield_mesh(heights, grid);
  meshing::write_mesh(terrain, dir / "terrain.obj");
  visibility::Camera camera;
  camera.eye = {1.9, -2.6, 2.3};
  camera.target = {0.0, 0.05, -0.2};
  camera.fov = 38.0;
  camera.width = 960;
  camera.height = 640;
  visibility::HlrOptions all;
  all.edges.all_edges = true;
  both(visibility::draw_appel(terrain, visibility::make_view(camera), all), "terrain_hidden_lines");
  // The tree and the tetrahedron: feature lines, hidden ones removed.
  const visibility::HlrOptions feature;
  visibility::Camera tree_camera = camera;
  tree_camera.eye = {5.5, -7.0, 3.2};
  tree_camera.target = {0.0, 0.0, 1.55};
  tree_camera.fov = 28.0;
  tree_camera.width = 720;
  tree_camera.height = 800;
  both(
      visibility::draw_appel(fractals::fractal_tree(), visibility::make_view(tree_camera), feature),
      "fractal_tree");
  visibility::Camera tetra_camera = camera;
  tetra_camera.eye = {3.0, -1.1, 1.9};
  tetra_camera.target = {0.0, 0.0, 0.3};
  tetra_camera.fov = 26.0;
  tetra_camera.width = 800;
  tetra_camera.height = 720;
  both(visibility::draw_appel(fractals::sierpinski_tetrahedron(4),
                              visibility::make_view(tetra_camera), feature),
       "sierpinski_tetrahedron");
  // The self-squaring sets.
  const fractals::PlaneView whole{{-0.6, 0.0}, 2.6, 960, 720};
  meshing::write_raster(
      fractals::colorize_escape(fractals::mandelbrot(whole), fractals::Palette::ultra),
      dir / "mandelbrot.png");
  const fractals::PlaneView seahorse{{-0.743, 0.131}, 0.01, 960, 540};
  meshing::write_raster(
      fractals::colorize_escape(fractals::mandelbrot(seahorse), fractals::Palette::ultra),
      dir / "mandelbrot_seahorse.png");
  const glm::dvec2 c{-0.8, 0.156};
  const fractals::PlaneView plane{{0.0, 0.0}, 2.0, 960, 640};
  meshing::write_raster(
      fractals::colorize_escape(fractals::julia(c, plane), fractals::Palette::fire),
      dir / "julia.png");
  meshing::write_raster(
      fractals::ink_image(
          fractals::point_density(fractals::julia_modified_inverse_iteration(c, plane, 6), plane),
          {0.01, 0.03, 0.12}),
      dir / "julia_inverse_iteration.png");
  // Clouds and the fern.
  meshing::write_raster(fractals::clouds({}, {{-1.5, -1.0}, {1.5, 1.0}}, 960, 640),
                        dir / "clouds.png");
  const auto fern = fractals::ifs_random(fractals::barnsley_fern(), 3'000'000);
  meshing::write_raster(
      fractals::ink_image(fractals::point_density(fern, {{0.25, 5.0}, 10.6, 540, 960})),
      dir / "fern.png");
  // The gasket and the snowflake.
  std::vector<std::vector<glm::dvec2>> triangles;
  for (const auto& t : fractals::sierpinski_gasket(6)) triangles.push_back({t[0], t[1], t[2]});
  visibility::PlaneFigureOptions filled;
  filled.filled = true;
  filled.title = "Sierpinski gasket, depth 6: 729 triangles";
  const auto gasket = visibility::plane_figure(triangles, filled);
  visibility::write_figure(gasket, dir / "sierpinski.svg");
  visibility::write_figure(gasket, dir / "sierpinski.png");
  visibility::PlaneFigureOptions outline;
  outline.title = "Koch snowflake, depth 5: 3072 sides";
  const auto snowflake = visibility::plane_figure({fractals::koch_snowflake(5)}, outline);
  visibility::write_figure(snowflake, dir / "koch_snowflake.svg");
  visibility::write_figure(snowflake, dir / "koch_snowflake.png");
}

// Shaded images through the same pipeline as `sightline render`: the teapot
// (Gouraud and flat, a warm point light and a cool fill), diamond-square
// terrain in low sun, and the seven hidden-surface solvers on one scene with
// the work each did.
void write_shaded_gallery(const std::filesystem::path& dir) {
  meshing::TessellationOptions fine;
  fine.grid_u = fine.grid_v = 12;
  const auto teapot = meshing::tessellate(meshing::teapot(), fine);
  visibility::Camera camera;
  camera.eye = {5.2, -7.5, 5.0};
  camera.target = {0.25, 0.0, 1.35};
  camera.fov = 30.0;
  camera.width = 960;
  camera.height = 720;
  visibility::ShadingOptions s;
  s.ambient = glm::dvec3(0.12, 0.13, 0.16);
  s.material.k_a = s.material.k_d = glm::dvec3(0.72, 0.26, 0.11);
  s.background = glm::dvec3(0.93, 0.94, 0.96);
  visibility::Light key, fill;
  key.position = {7.0, -3.0, 9.0};
  key.intensity = glm::dvec3(1.0, 0.93, 0.82);
  fill.directional = true;
  fill.direction = {-1.0, -0.6, 0.25};
  fill.intensity = glm::dvec3(0.22, 0.3, 0.45);
  s.lights = {key, fill};
  const auto zbuffer = visibility::hidden_surface_solvers()[0];
  const visibility::View view = visibility::make_view(camera);
  meshing::write_raster(visibility::render(teapot, view, zbuffer, s).image,
                        dir / "teapot_shaded.png");
  s.model = visibility::ShadingModel::flat;
  meshing::write_raster(visibility::render(teapot, view, zbuffer, s).image,
                        dir / "teapot_flat.png");

  // Terrain: fBm noise (H = 0.9) on 513 x 513 samples, 524288 triangles,
  // as `fractal terrain --method noise --size 513 --sigma 0.3 --hurst 0.9
  // --seed 11 --frequency 1.2 --scale 1,1,0.45`.
  meshing::HeightfieldMeshOptions flatter;
  flatter.scale = {1.0, 1.0, 0.45};
  const auto terrain = meshing::heightfield_mesh(
      fractals::fbm_noise_heightfield({{0.9, 0.3, 11}, 1.2, 0}, {}, 513, 513), flatter);
  visibility::Camera above;
  above.eye = {0.2, -2.2, 0.9};
  above.target = {0.0, 0.2, -0.1};
  above.fov = 50.0;
  above.width = 960;
  above.height = 640;
  visibility::ShadingOptions sun;
  sun.ambient = glm::dvec3(0.12, 0.14, 0.18);
  sun.material.k_a = sun.material.k_d = glm::dvec3(0.40, 0.36, 0.27);
  sun.background = glm::dvec3(0.62, 0.74, 0.88);
  visibility::Light low_sun;
  low_sun.directional = true;
  low_sun.direction = {-0.5, -0.6, 0.6};
  low_sun.intensity = glm::dvec3(1.0, 0.94, 0.84);
  sun.lights = {low_sun};
  meshing::write_raster(
      visibility::render(terrain, visibility::make_view(above), zbuffer, sun).image,
      dir / "terrain_shaded.png");

  // The seven solvers on the teapot (its handle and spout pierce the body),
  // each image written, with one line of work per solver.
  const auto coarse = meshing::tessellate(meshing::teapot(), {});
  visibility::Camera small = camera;
  small.width = 320;
  small.height = 240;
  const visibility::View small_view = visibility::make_view(small);
  s.model = visibility::ShadingModel::gouraud;
  std::string work;
  for (const auto& solver : visibility::hidden_surface_solvers()) {
    const auto r = visibility::render(coarse, small_view, solver, s);
    meshing::write_raster(r.image, dir / ("hidden_surface_" + std::string(solver.name) + ".png"));
    work += "solver=" + std::string(solver.name) +
            " triangles=" + std::to_string(r.scene.triangles.size());
    for (const auto& [key_name, value] : r.stats.work)
      work += " " + key_name + "=" + std::to_string(value);
    work += "\n";
    if (solver.name == "zbuffer")
      meshing::write_raster(visibility::face_id_image(r.scene, r.buffer),
                            dir / "hidden_surface_face_ids.png");
  }
  core::atomic_write_text(dir / "hidden_surface_solvers.txt", work);
}

// A composed scene (the README's example): its files written into
// DIR/scenes, then read back as `hlr` and `render` read them, drawn with
// hidden lines (each object on its layer) and shaded.
void write_scene_gallery(const std::filesystem::path& dir) {
  const std::filesystem::path folder = dir / "scenes";
  std::filesystem::create_directories(folder);
  for (const auto& file : kDemoSceneFiles) core::atomic_write_text(folder / file.name, file.text);
  const std::filesystem::path path = folder / "composed.json";
  const scene::Scene s = scene::read_scene_file(path);
  const scene::PlacedScene placed = scene::place(s, path.string());
  const visibility::View view =
      visibility::make_view(visibility::frame_camera(s.camera, placed.box));
  const scene::Composition composed = scene::compose(placed, &view);
  visibility::HlrOptions options;
  options.keep_hidden = s.drawing.hidden_dashed.value_or(false);
  const auto drawing = visibility::draw_appel(composed.world, view, options);
  visibility::write_line_drawing(drawing, dir / "scene_hidden_lines.svg");
  visibility::write_line_drawing(drawing, dir / "scene_hidden_lines.png");
  visibility::ShadingOptions shading;
  shading.ambient = s.lights.ambient.value_or(shading.ambient);
  shading.lights = s.lights.lights;
  meshing::write_raster(
      visibility::render(composed.world, view, visibility::hidden_surface_solvers()[0], shading)
          .image,
      dir / "scene_shaded.png");
}

}  // namespace

void register_demo(CLI::App& app) {
  auto out = std::make_shared<std::string>("out");
  auto* demo = app.add_subcommand(
      "demo",
      "Write the gallery (curve files and their plots, hidden-line drawings; SVG and PNG) into a "
      "directory");
  demo->add_option("--out", *out, "Output directory (created if missing)")->capture_default_str();
  set_examples(demo, {"sightline demo", "sightline demo --out gallery"});
  demo->callback([out] {
    const std::filesystem::path dir(*out);
    std::error_code error;
    std::filesystem::create_directories(dir, error);
    if (error || !std::filesystem::is_directory(dir)) {
      throw core::InputError(dir.string() + ": cannot create the output directory" +
                             (error ? ": " + error.message() : std::string()));
    }
    for (const auto& example : kExamples) {
      const std::string file = std::string(example.name) + ".json";
      std::vector<visibility::PlotCurve> curves;
      for (const auto& entry : scene::parse_curve_file(example.json, file)) {
        curves.push_back(to_plot_curve(entry));
      }
      visibility::PlotOptions options;
      options.title = example.title;
      options.basis = example.basis;
      options.levels = example.levels;
      const auto figure = visibility::plot_curves(curves, options);
      core::atomic_write_text(dir / file, std::string(example.json) + "\n");
      visibility::write_figure(figure, dir / (std::string(example.name) + ".svg"));
      visibility::write_figure(figure, dir / (std::string(example.name) + ".png"), 1.5);
    }
    // The teapot: its patches, its figure, and its tessellation.
    const auto patches = meshing::teapot();
    core::atomic_write_text(dir / "teapot.bpt", meshing::format_bezier_patches(patches));
    const auto figure = teapot_figure();
    visibility::write_figure(figure, dir / "teapot.svg");
    visibility::write_figure(figure, dir / "teapot.png", 1.5);
    meshing::TessellationOptions options;
    options.tolerance = 0.005;
    meshing::write_mesh(meshing::tessellate(patches, options), dir / "teapot.obj");
    write_hidden_line_gallery(dir);
    write_fractal_gallery(dir);
    write_shaded_gallery(dir);
    write_scene_gallery(dir);
  });
}

}  // namespace sightline::apps
