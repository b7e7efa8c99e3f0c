// sightline demo [--out DIR]: the gallery. Writes the scene files of
// examples/scenes into DIR/scenes and the built-in curve and patch files into
// DIR, makes every picture by running the sightline command line that the
// page shows (plot, hlr, render, fractal; in DIR, through apps/program), and
// writes DIR/index.html, one page with every picture, its command and the
// files it was made from.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "apps/commands.h"
#include "apps/demo_scenes.h"
#include "apps/gallery_page.h"
#include "apps/help.h"
#include "apps/program.h"
#include "core/atomic_write.h"
#include "core/input_error.h"
#include "core/progress.h"
#include "meshing/bezier_patch_file.h"
#include "meshing/teapot.h"
#include "visibility/solvers.h"

namespace sightline::apps {

namespace {

// Runs a sightline command line in the gallery's folder, as the page shows
// it; returns what it wrote to std::cerr (its summary line).
std::string run_in(const std::filesystem::path& dir, const std::vector<std::string>& words) {
  std::ostringstream said;
  std::streambuf* const cerr = std::cerr.rdbuf(said.rdbuf());
  const auto home = std::filesystem::current_path();
  std::filesystem::current_path(dir);
  try {
    run_command(words);
  } catch (...) {
    std::filesystem::current_path(home);
    std::cerr.rdbuf(cerr);
    throw;
  }
  std::filesystem::current_path(home);
  std::cerr.rdbuf(cerr);
  return said.str();
}

// The words of a command line written with single spaces and no quotes.
std::vector<std::string> words_of(const std::string& command) {
  std::vector<std::string> words;
  std::istringstream in(command);
  for (std::string word; in >> word;) words.push_back(word);
  return words;
}

std::string run_in(const std::filesystem::path& dir, const std::string& command) {
  return run_in(dir, words_of(command));
}

// The command line as a shell reads it back: words with spaces or shell
// characters in single quotes.
std::string shell_line(const std::vector<std::string>& words) {
  std::string line = "sightline";
  for (const auto& w : words) {
    const bool plain = w.find_first_of(" \t'\"\\$`!*?(){}[];&|<>#~") == std::string::npos;
    std::string quoted;
    for (const char c : w) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    line += " " + (plain ? w : "'" + quoted + "'");
  }
  return line;
}

// run_in, and the picture it made added to `section` with its command.
void make(const std::filesystem::path& dir, const std::vector<std::string>& words,
          GalleryPicture picture, GallerySection& section) {
  const auto start = std::chrono::steady_clock::now();
  run_in(dir, words);
  picture.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  picture.command = shell_line(words);
  section.pictures.push_back(std::move(picture));
}

void make(const std::filesystem::path& dir, const std::string& command, GalleryPicture picture,
          GallerySection& section) {
  make(dir, words_of(command), std::move(picture), section);
}

// A curve file of the gallery and the `plot` options it is drawn with.
struct Example {
  const char* name;
  const char* title;
  const char* caption;
  std::vector<std::string> plot_options;
  const char* json;
};

const Example kExamples[] = {
    {"bezier",
     "A cubic Bezier curve and its Bernstein blending functions",
     "Control polygon, convex hull (CGAL), and the four Bernstein polynomials of degree 3 that "
     "weight the control points.",
     {"--basis"},
     R"json({
  "type": "bezier", "name": "cubic Bezier",
  "points": [[0, 0], [1, 2.2], [3, 2.6], [4, 0.4]]
})json"},
    {"knot_kinds",
     "One control polygon, three knot vectors (order 4)",
     "The same seven control points with open, periodic and non-uniform knots; dots mark the curve "
     "at its knots.",
     {},
     R"json([
  {"type": "bspline", "name": "open (clamped)", "order": 4, "knots": "open",
   "points": [[0, 0], [1, 2], [2.5, 2.4], [3.5, 0.2], [5, 0.4], [6, 2.4], [7, 1.6]]},
  {"type": "bspline", "name": "periodic (uniform)", "order": 4, "knots": "periodic",
   "points": [[0, 0], [1, 2], [2.5, 2.4], [3.5, 0.2], [5, 0.4], [6, 2.4], [7, 1.6]]},
  {"type": "bspline", "name": "non-uniform", "order": 4,
   "knots": [0, 0, 0, 0, 0.5, 0.6, 2.5, 4, 4, 4, 4],
   "points": [[0, 0], [1, 2], [2.5, 2.4], [3.5, 0.2], [5, 0.4], [6, 2.4], [7, 1.6]]}
])json"},
    {"periodic_basis",
     "Order 3, periodic knots {0, ..., 6}: every level of Cox-de Boor",
     "Every level B_{k,1} .. B_{k,3} of the Cox-de Boor recursion over the whole knot range, the "
     "domain shaded.",
     {"--basis", "--levels"},
     R"json({
  "type": "bspline", "name": "periodic quadratic", "order": 3, "knots": "periodic",
  "points": [[0, 0], [1, 2], [3, 2], [4, 0]]
})json"},
    {"open_basis",
     "Order 4 (cubic), open knots: the curve ends at its end points",
     "Clamped knots: the first and last blending functions reach 1 at the ends, so the curve "
     "starts and ends at its end points.",
     {"--basis"},
     R"json({
  "type": "bspline", "name": "open cubic", "degree": 3, "knots": "open",
  "points": [[0, 0], [0.5, 1.8], [2, 2.4], [3, 0.6], [4.5, 0.2], [5.5, 1.8], [7, 2]]
})json"},
    {"continuity",
     "Joints: C2, C1, C0 from knots of multiplicity 1, 2, 3 (order 4); G1 from collinear control "
     "points",
     "A cubic B-spline with knots of multiplicity 1, 2, 3 and 3 (the last between collinear "
     "control points) and four cubic Bezier curves joined end to end; each joint is marked with "
     "its parametric (C) and geometric (G) continuity, measured from the derivatives on either "
     "side (plot --joints).",
     {"--joints", "--no-hull"},
     R"json([
  {"type": "bspline", "name": "cubic B-spline", "order": 4,
   "knots": [0, 0, 0, 0, 1, 2, 2, 3, 3, 3, 4, 4, 4, 5, 5, 5, 5],
   "points": [[0, 0], [1, 2], [2.5, 2.5], [3.5, 0.5], [5, 0], [6, 2], [7, 3], [8, 1], [9, 0.5],
              [10, 1.5], [12, 3.5], [13, 2.5], [14, 0.5]]},
  {"type": "bezier", "name": "Bezier a",
   "points": [[0, -5], [1, -3.5], [2, -4.5], [3, -4.5]]},
  {"type": "bezier", "name": "Bezier b (C2 with a)",
   "points": [[3, -4.5], [4, -4.5], [5, -3.5], [6, -4]]},
  {"type": "bezier", "name": "Bezier c (C1 with b)",
   "points": [[6, -4], [7, -4.5], [8, -5.5], [9, -5]]},
  {"type": "bezier", "name": "Bezier d (G1 with c)",
   "points": [[9, -5], [11, -4], [12, -3.5], [13, -5]]}
])json"},
    {"nurbs_circle",
     "A rational quadratic B-spline (NURBS) that is an exact circle",
     "Nine control points, weights 1 and 1/sqrt(2), double knots: exactly a circle, not an "
     "approximation.",
     {},
     R"json({
  "type": "bspline", "name": "NURBS circle", "order": 3,
  "knots": [0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4],
  "points": [[1, 0], [1, 1], [0, 1], [-1, 1], [-1, 0], [-1, -1], [0, -1], [1, -1], [1, 0]],
  "weights": [1, 0.70710678118654752, 1, 0.70710678118654752, 1, 0.70710678118654752, 1,
              0.70710678118654752, 1]
})json"},
    {"interpolation",
     "Interpolation (through the points) vs approximation (near them)",
     "Catmull-Rom and C2 cubic interpolation pass through the data points; the cubic B-spline with "
     "them as control points only approaches them.",
     {},
     R"json([
  {"type": "catmull-rom", "name": "Catmull-Rom",
   "points": [[0, 0], [1, 1.6], [2.2, 1.9], [3, 0.4], [4.2, 0.1], [5, 1.5], [6.2, 2]]},
  {"type": "interpolating", "name": "C2 cubic interpolation",
   "points": [[0, 0], [1, 1.6], [2.2, 1.9], [3, 0.4], [4.2, 0.1], [5, 1.5], [6.2, 2]]},
  {"type": "bspline", "name": "cubic B-spline", "order": 4, "knots": "open",
   "points": [[0, 0], [1, 1.6], [2.2, 1.9], [3, 0.4], [4.2, 0.1], [5, 1.5], [6.2, 2]]}
])json"},
};

// The hidden-line drawings, each made by `hlr` from its scene file: the
// teapot's feature lines with the hidden ones dashed (Appel), its haloed
// wireframe, its iso-parameter and intersection lines, its hatched tone, the
// boxes by Roberts' algorithm, and contour lines of a terrain.
void write_hidden_line_gallery(const std::filesystem::path& dir, GallerySection& section) {
  const struct {
    const char* scene;
    const char* picture;
    const char* title;
    const char* caption;
  } drawings[] = {
      {"teapot", "teapot_hidden_lines", "The Utah teapot, hidden lines dashed",
       "16 x 16 cells a patch; feature lines (silhouettes, creases, borders) by Appel's "
       "quantitative invisibility, in perspective."},
      {"teapot_wireframe", "teapot_haloed_wireframe", "The teapot's wireframe, haloed",
       "Every edge of 6 x 6 cells a patch, the visible ones, each broken for 3 px where a nearer "
       "line crosses it."},
      {"boxes", "boxes_roberts", "Convex solids by Roberts' algorithm",
       "Three boxes on a floor: each edge tested against every solid, hidden parts dashed."},
      {"teapot_iso", "teapot_iso_lines", "Iso-parameter lines and intersection lines",
       "4 x 4 iso-parameter lines a patch on the tessellation's own grid (tessellated to 0.25 px "
       "in the image), and the curves where the spout and handle pass into the body, from exact "
       "triangle crossings; hidden parts dashed."},
      {"teapot_hatched", "teapot_hatched", "Tone drawn with lines, for pen plotters",
       "The Gouraud tone of a low sun, hatched at 50 degrees below 0.75, crossed at -40 below "
       "0.5 and at 95 below 0.28: each triangle's region below a level cut exactly, strokes "
       "chained across faces, one pen per family (hatch-1, hatch-2, hatch-3)."},
      {"terrain_contours", "terrain_contours", "Contour lines, hidden where ridges hide them",
       "fBm hills (257 x 257 samples) with a contour every 0.02 of height, computed on the "
       "faces and hidden by the terrain itself (Appel); silhouettes and borders."},
  };
  for (const auto& d : drawings) {
    const std::string scene = std::string("scenes/") + d.scene + ".json";
    make(dir, "hlr " + scene + " -o " + d.picture + ".svg",
         {std::string(d.picture) + ".svg", d.title, d.caption, "", scene}, section);
    run_in(dir, "hlr " + scene + " -o " + d.picture + ".png");
  }
}

// The fractals, each made by the command the page shows: terrain as a
// hidden-line drawing (Appel, every grid line) and as a heightfield, the tree
// and the Sierpinski tetrahedron (feature lines, hidden ones removed), the
// escape-time sets, inverse iteration, clouds, the fern, the gasket and the
// snowflake.
void write_fractal_gallery(const std::filesystem::path& dir, GallerySection& section) {
  make(dir, "hlr scenes/terrain_wireframe.json -o terrain_hidden_lines.svg",
       {"terrain_hidden_lines.svg", "Diamond-square terrain, hidden lines removed",
        "65 x 65 samples (H = 0.75) as quads, every grid line, Appel's algorithm.", "",
        "scenes/terrain_wireframe.json"},
       section);
  run_in(dir, "hlr scenes/terrain_wireframe.json -o terrain_hidden_lines.png");
  run_in(dir, "fractal terrain --size 65 --hurst 0.75 --sigma 0.6 --seed 7 --quads -o terrain.obj");
  make(dir,
       "fractal terrain --size 513 --hurst 0.75 --sigma 0.6 --seed 7 -o terrain_heightfield.png",
       {"terrain_heightfield.png", "The heightfield itself",
        "Diamond-square, 513 x 513 samples, written as a 16-bit grey PNG (the lowest point black, "
        "the highest white); hillshade and render read it back as terrain.",
        "", ""},
       section);
  make(dir, "hillshade terrain_heightfield.png --z-factor 100 --north top -o terrain_hillshade.png",
       {"terrain_hillshade.png", "Its shaded relief",
        "The heightfield as GIS tools shade it: Horn's slope and aspect under a sun in the "
        "north-west, 45 degrees up, heights times 100 (pixel for pixel what gdaldem hillshade "
        "-compute_edges gives, north up).",
        "", ""},
       section);
  make(dir, "hlr scenes/tree.json -o fractal_tree.svg",
       {"fractal_tree.svg", "A 3D fractal tree",
        "Tapered prisms, 3 branches per level, 6 levels, one polyhedron; feature lines.", "",
        "scenes/tree.json"},
       section);
  run_in(dir, "hlr scenes/tree.json -o fractal_tree.png");
  make(dir, "hlr scenes/sierpinski_tetrahedron.json -o sierpinski_tetrahedron.svg",
       {"sierpinski_tetrahedron.svg", "The Sierpinski tetrahedron",
        "4^4 = 256 tetrahedra as one polyhedron; feature lines, hidden ones removed.", "",
        "scenes/sierpinski_tetrahedron.json"},
       section);
  run_in(dir, "hlr scenes/sierpinski_tetrahedron.json -o sierpinski_tetrahedron.png");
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

// Shaded images, each made by `render` from its scene file: the teapot
// (Gouraud and flat, a warm point light and a cool fill), fBm terrain of 2M
// triangles in a low sun with shadows, sky and haze (and as a hidden-line
// drawing), and the eight hidden-surface solvers on one scene, each with the
// work it did, and the A-buffer's edges beside the z-buffer's.
void write_shaded_gallery(const std::filesystem::path& dir, GallerySection& shaded,
                          GallerySection& solvers) {
  const std::string teapot = "render scenes/teapot_lit.json --background 0.93,0.94,0.96";
  make(dir, teapot + " -o teapot_shaded.png",
       {"teapot_shaded.png", "The teapot, Gouraud shading",
        "12 x 12 cells a patch; a warm point light and a cool sun, ambient and diffuse "
        "reflection, z-buffer.",
        "", "scenes/teapot_lit.json"},
       shaded);
  make(dir, teapot + " --shading flat -o teapot_flat.png",
       {"teapot_flat.png", "The teapot, flat shading",
        "One intensity per face, lit at its centroid: the same lights.", "",
        "scenes/teapot_lit.json"},
       shaded);
  make(dir, "render scenes/terrain_lit.json -o terrain_shaded.png",
       {"terrain_shaded.png", "Fractal terrain in a low sun",
        "fBm gradient noise, H = 0.9, 1025 x 1025 samples (2,097,152 triangles) and a lake: "
        "the built-in terrain ramp by height, a low warm sun casting shadows (shadow rays "
        "through a bounding volume hierarchy), a sky graded by elevation and haze; "
        "the A-buffer, 4 x 4 subsamples a pixel.",
        "", "scenes/terrain_lit.json"},
       shaded);
  make(dir, "hlr scenes/terrain.json -o terrain_feature_lines.png",
       {"terrain_feature_lines.png", "The same terrain as a hidden-line drawing",
        "Its silhouettes, borders and creases over 30 degrees, hidden ones removed (Appel); "
        "drawn as PNG (the SVG of so many lines is heavy for a browser).",
        "", "scenes/terrain.json"},
       shaded);
  // The eight solvers on the teapot (its handle and spout pierce the body).
  std::string work;
  for (const auto& solver : visibility::hidden_surface_solvers()) {
    const std::string name(solver.name);
    const std::string file = "hidden_surface_" + name + ".png";
    const auto start = std::chrono::steady_clock::now();
    const std::string line =
        run_in(dir, teapot + " --grid 8x8 --size 320x240 --stats --solver " + name + " -o " + file);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // The work, without the timings.
    const auto from = line.find(" triangles="), to = line.find(" load_ms=");
    const std::string done = from != std::string::npos && to != std::string::npos
                                 ? line.substr(from + 1, to - from - 1)
                                 : std::string();
    work += "solver=" + name + " " + done + "\n";
    solvers.pictures.push_back(
        {file, name + " (" + std::string(space_name(solver.space)) + ")",
         std::string(solver.summary) + ". Work: " + done + ".",
         "sightline " + teapot + " --grid 8x8 --size 320x240 --solver " + name + " -o " + file,
         "scenes/teapot_lit.json", seconds});
  }
  core::atomic_write_text(dir / "hidden_surface_solvers.txt", work);
  // The spout's edges, 5 times: one sample a pixel against the A-buffer's 16.
  for (const char* name : {"zbuffer", "abuffer"}) {
    const std::string file = std::string("hidden_surface_crop_") + name + ".png";
    make(dir,
         teapot + " --grid 8x8 --size 320x240 --solver " + name +
             " --crop 196,112,64,48 --zoom 5 -o " + file,
         {file, std::string(name) + ", the spout's edges enlarged 5 times",
          std::string(name) == "zbuffer"
              ? "One sample at each pixel centre: every edge a staircase."
              : "Coverage masks of 4 x 4 subsamples, resolved front to back: each pixel the "
                "mean of what its subsamples see.",
          "", "scenes/teapot_lit.json"},
         solvers);
  }
}

// A composed scene (the README's example), drawn with hidden lines (each
// object on its layer) and shaded, by the commands the page shows.
void write_scene_gallery(const std::filesystem::path& dir, GallerySection& section) {
  make(dir, "hlr scenes/composed.json -o scene_hidden_lines.svg",
       {"scene_hidden_lines.svg", "A composed scene, one pen per object",
        "The teapot, a revolved vase, two boxes, a spiral and a terrain on a floor, each object "
        "on its own Inkscape layer; hidden lines dashed.",
        "", "scenes/composed.json"},
       section);
  run_in(dir, "hlr scenes/composed.json -o scene_hidden_lines.png");
  make(dir, "render scenes/composed.json -o scene_shaded.png",
       {"scene_shaded.png", "The same scene, shaded",
        "Each object's material and the scene's lights, z-buffer.", "", "scenes/composed.json"},
       section);
}

}  // namespace

void register_demo(CLI::App& app) {
  auto out = std::make_shared<std::string>("out");
  auto* demo = app.add_subcommand(
      "demo",
      "Write the gallery into a directory: curve plots, hidden-line drawings, shaded images and "
      "fractals (SVG and PNG), the scene files they are made from, and index.html, a page that "
      "shows them with the command that makes each");
  demo->add_option("--out", *out, "Output directory (created if missing)")->capture_default_str();
  set_examples(demo, {"sightline demo", "sightline demo --out gallery"});
  demo->callback([out] {
    const auto start = std::chrono::steady_clock::now();
    std::optional<core::ProgressTask> progress;  // the demo's five parts: curves, ..., shading
    progress.emplace("demo", 5.0);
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
      const std::string name = example.name, file = name + ".json";
      core::atomic_write_text(dir / file, std::string(example.json) + "\n");
      std::vector<std::string> plot = {"plot", file, "--title", example.title};
      plot.insert(plot.end(), example.plot_options.begin(), example.plot_options.end());
      auto with = [&plot](std::vector<std::string> more) {
        more.insert(more.begin(), plot.begin(), plot.end());
        return more;
      };
      make(dir, with({"-o", name + ".svg"}),
           {name + ".svg", example.title, example.caption, "", file}, plots);
      run_in(dir, with({"--scale", "1.5", "-o", name + ".png"}));
    }
    // The teapot: its patches, one file a part, plotted from the front, and
    // its tessellation.
    const auto patches = meshing::teapot();
    core::atomic_write_text(dir / "teapot.bpt", meshing::format_bezier_patches(patches));
    std::vector<std::string> teapot_plot = {"plot"};
    std::filesystem::create_directories(dir / "teapot");
    for (const auto& part : meshing::teapot_parts()) {
      const std::string file = "teapot/" + std::string(part.name) + ".bpt";
      core::atomic_write_text(dir / file, meshing::format_bezier_patches(std::span(patches).subspan(
                                              part.first, static_cast<std::size_t>(part.count))));
      teapot_plot.push_back(file);
    }
    teapot_plot.insert(teapot_plot.end(),
                       {"--axes", "xz", "--title",
                        "The Utah teapot: 32 bicubic patches, iso-parameter lines (front view, "
                        "all lines)"});
    auto teapot_with = [&teapot_plot](std::vector<std::string> more) {
      more.insert(more.begin(), teapot_plot.begin(), teapot_plot.end());
      return more;
    };
    make(dir, teapot_with({"-o", "teapot.svg"}),
         {"teapot.svg", "The Utah teapot's 32 bicubic Bezier patches",
          "Iso-parameter lines of every patch, front view, one file and one colour a part "
          "(teapot/*.bpt).",
          "", "teapot.bpt"},
         plots);
    run_in(dir, teapot_with({"--scale", "1.5", "-o", "teapot.png"}));
    run_in(dir, "tessellate teapot.bpt --tol 0.005 -o teapot.obj");
    // The scene files first: the pictures below are made from them.
    std::filesystem::create_directories(dir / "scenes");
    for (const auto& scene_file : kDemoSceneFiles)
      core::atomic_write_text(dir / "scenes" / scene_file.name, scene_file.text);
    progress->advance();
    write_hidden_line_gallery(dir, hidden);
    progress->advance();
    write_scene_gallery(dir, scenes);
    progress->advance();
    write_fractal_gallery(dir, fractal);
    progress->advance();
    write_shaded_gallery(dir, shaded, solvers);
    progress->advance();
    const std::vector<GallerySection> sections = {plots, hidden, scenes, fractal, shaded, solvers};
    core::atomic_write_text(dir / "index.html", gallery_page(sections));
    // The time of each picture's command, for scripts/demo_bench.sh.
    std::string times;
    for (const auto& section : sections)
      for (const auto& p : section.pictures)
        if (p.seconds >= 0) times += std::to_string(p.seconds) + "\t" + p.file + "\n";
    core::atomic_write_text(dir / "demo_times.tsv", times);
    progress.reset();  // its last line before the summary
    std::size_t pictures = 0;
    for (const auto& section : sections) pictures += section.pictures.size();
    std::cerr << "sightline demo: " << pictures << " pictures and the files they are made from in "
              << dir.string() << " ("
              << std::lround(std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
                                 .count())
              << " s); open " << (dir / "index.html").string() << "\n";
  });
}

}  // namespace sightline::apps
