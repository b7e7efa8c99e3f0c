// sightline demo [--out DIR]: the gallery. Writes each built-in example curve
// file and its plots (SVG and PNG) into DIR, through the same reader and
// plotter as `sightline plot`, hidden-line drawings of the teapot and of
// boxes on a floor through the same code as `sightline hlr`, the fractals
// through the same generators as `sightline fractal`, and shaded images
// through the same pipeline as `sightline render`.
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "apps/commands.h"
#include "apps/demo_scenes.h"
#include "apps/gallery_page.h"
#include "apps/help.h"
#include "apps/plot.h"
#include "apps/program.h"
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

// Runs a sightline command line (words separated by single spaces) in the
// gallery's folder, as the page shows it.
void run_in(const std::filesystem::path& dir, const std::string& command) {
  std::vector<std::string> words;
  std::istringstream in(command);
  for (std::string word; in >> word;) words.push_back(word);
  const auto home = std::filesystem::current_path();
  std::filesystem::current_path(dir);
  try {
    run_command(words);
  } catch (...) {
    std::filesystem::current_path(home);
    throw;
  }
  std::filesystem::current_path(home);
}

// run_in, and the picture it made added to `section` with its command.
void make(const std::filesystem::path& dir, const std::string& command, GalleryPicture picture,
          GallerySection& section) {
  run_in(dir, command);
  picture.command = "sightline " + command;
  section.pictures.push_back(std::move(picture));
}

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
void write_hidden_line_gallery(const std::filesystem::path& dir, GallerySection& section) {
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
  section.pictures.push_back({"teapot_hidden_lines.svg", "The Utah teapot, hidden lines dashed",
                              "16 x 16 cells a patch; feature lines (silhouettes, creases, "
                              "borders) by Appel's quantitative invisibility, perspective.",
                              "", "teapot.bpt"});
  meshing::TessellationOptions coarse;
  coarse.grid_u = coarse.grid_v = 6;
  visibility::HlrOptions all;
  all.edges.all_edges = true;
  visibility::LineOutputOptions halo;
  halo.halo = 3.0;
  both(visibility::draw_appel(meshing::tessellate(meshing::teapot(), coarse), view, all),
       "teapot_haloed_wireframe", halo);
  section.pictures.push_back({"teapot_haloed_wireframe.svg", "The teapot's wireframe, haloed",
                              "Every edge of 6 x 6 cells a patch, visible ones only, each "
                              "broken for 3 px where a nearer line crosses it.",
                              "", "teapot.bpt"});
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
  section.pictures.push_back({"boxes_roberts.svg", "Convex solids by Roberts' algorithm",
                              "Three boxes on a floor: each edge tested against every solid, "
                              "hidden parts dashed.",
                              "", "boxes.obj"});
}

// The fractals: terrain as a hidden-line drawing (Appel, every grid line);
// then, made by the commands the page shows, the tree and the Sierpinski
// tetrahedron (feature lines, hidden ones removed), the escape-time sets,
// inverse iteration, clouds, the fern, the gasket and the snowflake.
void write_fractal_gallery(const std::filesystem::path& dir, GallerySection& section) {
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
  const auto drawing = visibility::draw_appel(terrain, visibility::make_view(camera), all);
  visibility::write_line_drawing(drawing, dir / "terrain_hidden_lines.svg", {});
  visibility::write_line_drawing(drawing, dir / "terrain_hidden_lines.png", {});
  section.pictures.push_back(
      {"terrain_hidden_lines.svg", "Diamond-square terrain, hidden lines removed",
       "65 x 65 quads (H = 0.75), every grid line, Appel's algorithm.", "", "terrain.obj"});
  run_in(dir, "fractal tree -o fractal_tree.obj");
  make(dir,
       "hlr fractal_tree.obj --eye 5.5,-7,3.2 --target 0,0,1.55 --fov 28 --size 720x800 -o "
       "fractal_tree.svg",
       {"fractal_tree.svg", "A 3D fractal tree",
        "Tapered prisms, 3 branches per level, 6 levels, one polyhedron; feature lines.", "",
        "fractal_tree.obj"},
       section);
  run_in(dir,
         "hlr fractal_tree.obj --eye 5.5,-7,3.2 --target 0,0,1.55 --fov 28 --size 720x800 -o "
         "fractal_tree.png");
  run_in(dir, "fractal sierpinski-tetrahedron --depth 4 -o sierpinski_tetrahedron.obj");
  make(dir,
       "hlr sierpinski_tetrahedron.obj --eye 3,-1.1,1.9 --target 0,0,0.3 --fov 26 --size 800x720 "
       "-o sierpinski_tetrahedron.svg",
       {"sierpinski_tetrahedron.svg", "The Sierpinski tetrahedron",
        "4^4 = 256 tetrahedra as one polyhedron; feature lines, hidden ones removed.", "",
        "sierpinski_tetrahedron.obj"},
       section);
  run_in(dir,
         "hlr sierpinski_tetrahedron.obj --eye 3,-1.1,1.9 --target 0,0,0.3 --fov 26 --size "
         "800x720 -o sierpinski_tetrahedron.png");
  make(dir, "fractal mandelbrot --size 960x720 -o mandelbrot.png",
       {"mandelbrot.png", "The Mandelbrot set",
        "Escape time with smooth colouring, 1000 iterations.", "", ""},
       section);
  make(dir,
       "fractal mandelbrot --center -0.743,0.131 --scale 0.01 --size 960x540 -o "
       "mandelbrot_seahorse.png",
       {"mandelbrot_seahorse.png", "Seahorse valley", "A window 0.01 high at -0.743 + 0.131i.", "",
        ""},
       section);
  make(dir, "fractal julia --c -0.8,0.156 --scale 2 --size 960x640 --palette fire -o julia.png",
       {"julia.png", "A Julia set of z^2 + c", "c = -0.8 + 0.156i, escape time.", "", ""}, section);
  make(dir,
       "fractal julia --c -0.8,0.156 --scale 2 --size 960x640 --method inverse -o "
       "julia_inverse_iteration.png",
       {"julia_inverse_iteration.png", "The same Julia set by inverse iteration",
        "The modified inverse iteration: the backward orbit, a few points per pixel.", "", ""},
       section);
  make(dir, "fractal clouds --size 960x640 -o clouds.png",
       {"clouds.png", "Clouds", "Thresholded 2D fractional Brownian motion.", "", ""}, section);
  make(dir, "fractal ifs --points 3000000 --size 540x960 -o fern.png",
       {"fern.png", "Barnsley's fern", "An iterated function system, the chaos game.", "", ""},
       section);
  make(dir, "fractal sierpinski --depth 6 -o sierpinski.svg",
       {"sierpinski.svg", "The Sierpinski gasket", "Depth 6: 729 triangles.", "", ""}, section);
  run_in(dir, "fractal sierpinski --depth 6 -o sierpinski.png");
  make(dir, "fractal snowflake --depth 5 -o koch_snowflake.svg",
       {"koch_snowflake.svg", "The Koch snowflake", "Depth 5: 3072 sides.", "", ""}, section);
  run_in(dir, "fractal snowflake --depth 5 -o koch_snowflake.png");
}

// Shaded images through the same pipeline as `sightline render`: the teapot
// (Gouraud and flat, a warm point light and a cool fill), diamond-square
// terrain in low sun, and the seven hidden-surface solvers on one scene with
// the work each did.
void write_shaded_gallery(const std::filesystem::path& dir, GallerySection& shaded,
                          GallerySection& solvers) {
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
  shaded.pictures.push_back({"teapot_shaded.png", "The teapot, Gouraud shading",
                             "A warm point light and a cool fill light, ambient and diffuse "
                             "reflection, z-buffer.",
                             "", ""});
  shaded.pictures.push_back({"teapot_flat.png", "The teapot, flat shading",
                             "One colour per face: the same lights.", "", ""});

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
  shaded.pictures.push_back({"terrain_shaded.png", "Fractal terrain in a low sun",
                             "fBm noise, H = 0.9, 513 x 513 samples (524,288 triangles), "
                             "Gouraud, z-buffer.",
                             "", ""});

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
    const std::string file = "hidden_surface_" + std::string(solver.name) + ".png";
    meshing::write_raster(r.image, dir / file);
    std::string stats;
    for (const auto& [key_name, value] : r.stats.work)
      stats += " " + key_name + "=" + std::to_string(value);
    solvers.pictures.push_back({file, std::string(solver.name) + ": " + std::string(solver.summary),
                                "Work:" + stats + ".", "", ""});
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
void write_scene_gallery(const std::filesystem::path& dir, GallerySection& section) {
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
  section.pictures.push_back(
      {"scene_hidden_lines.svg", "A composed scene, one pen per object",
       "The teapot, a revolved vase, boxes, a spiral and a terrain on a floor; each object on its "
       "own Inkscape layer.",
       "sightline hlr scenes/composed.json -o scene_hidden_lines.svg", "scenes/composed.json"});
  section.pictures.push_back({"scene_shaded.png", "The same scene, shaded",
                              "Each object's material, the scene's lights, z-buffer (as "
                              "sightline render scenes/composed.json renders it).",
                              "", "scenes/composed.json"});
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
    GallerySection plots{"Curves", {}}, hidden{"Hidden lines", {}}, scenes{"Scenes", {}},
        fractal{"Fractals", {}}, shaded{"Shading", {}},
        solvers{"One scene, every hidden-surface solver", {}};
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
      plots.pictures.push_back(
          {std::string(example.name) + ".svg", example.title,
           "Control polygon, convex hull (CGAL) and the curve's points at its knots" +
               std::string(example.basis ? ", with the blending functions" : "") +
               ", as sightline plot draws the file.",
           "", file});
    }
    // The teapot: its patches, its figure, and its tessellation.
    const auto patches = meshing::teapot();
    core::atomic_write_text(dir / "teapot.bpt", meshing::format_bezier_patches(patches));
    const auto figure = teapot_figure();
    visibility::write_figure(figure, dir / "teapot.svg");
    visibility::write_figure(figure, dir / "teapot.png", 1.5);
    plots.pictures.push_back({"teapot.svg", "The Utah teapot's 32 bicubic Bezier patches",
                              "Iso-parameter lines of every patch, front view, one colour a part.",
                              "", "teapot.bpt"});
    meshing::TessellationOptions options;
    options.tolerance = 0.005;
    meshing::write_mesh(meshing::tessellate(patches, options), dir / "teapot.obj");
    write_hidden_line_gallery(dir, hidden);
    write_scene_gallery(dir, scenes);
    write_fractal_gallery(dir, fractal);
    write_shaded_gallery(dir, shaded, solvers);
    core::atomic_write_text(dir / "index.html",
                            gallery_page({plots, hidden, scenes, fractal, shaded, solvers}));
  });
}

}  // namespace sightline::apps
