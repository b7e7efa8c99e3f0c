// sightline fractal KIND [options] -o OUT: every generator of fractals/, one
// nested subcommand each. The output kind follows the extension: a mesh (.obj
// .off .ply .stl), an image (.png .exr .tif .tiff) or, for the 2D shapes, a
// vector figure (.svg; .png draws the figure). Requests that would exceed the
// memory budget are refused before any work.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "apps/commands.h"
#include "apps/help.h"
#include "apps/option_values.h"
#include "core/input_error.h"
#include "core/input_file.h"
#include "core/memory_budget.h"
#include "fractals/clouds.h"
#include "fractals/escape_time.h"
#include "fractals/fbm_noise.h"
#include "fractals/fractal_tree.h"
#include "fractals/generator_budget.h"
#include "fractals/ifs.h"
#include "fractals/inverse_iteration.h"
#include "fractals/koch.h"
#include "fractals/midpoint_displacement.h"
#include "fractals/point_density.h"
#include "fractals/sierpinski.h"
#include "fractals/terrain.h"
#include "meshing/heightfield.h"
#include "meshing/mesh_file.h"
#include "meshing/mesh_stats.h"
#include "meshing/raster.h"
#include "visibility/figure_file.h"
#include "visibility/hillshade.h"
#include "visibility/plane_figure.h"

namespace sightline::apps {

namespace {

using core::InputError;

enum class Output { mesh, image, figure };

// What the output path asks for, refusing kinds the generator cannot make.
Output output_kind(const std::string& path, bool mesh, bool image, bool figure,
                   const std::string& kind) {
  const std::string ext = core::lower_extension(path);
  if (figure && (ext == ".svg" || ext == ".png")) return Output::figure;
  if (mesh && meshing::is_mesh_path(path)) return Output::mesh;
  if (image && meshing::is_raster_path(path)) return Output::image;
  std::string allowed;
  if (mesh) allowed += " a mesh (.obj .off .ply .stl)";
  if (image)
    allowed += std::string(allowed.empty() ? "" : " or") + " an image (.png .exr .tif .tiff)";
  if (figure) allowed += std::string(allowed.empty() ? "" : " or") + " a figure (.svg .png)";
  throw core::InputError(path + ": fractal " + kind + " writes" + allowed + ", not '" +
                         std::filesystem::path(path).extension().string() + "'");
}

struct Common {
  std::string output;
  bool ascii = false;  // PLY as text
};

void write_mesh_reporting(const meshing::Polyhedron& mesh, const Common& common) {
  const std::string& path = common.output;
  meshing::MeshWriteOptions options;
  options.encoding = common.ascii ? meshing::MeshEncoding::ascii : meshing::MeshEncoding::binary;
  meshing::write_mesh(mesh, path, options);
  std::cerr << "sightline: " << meshing::format_stats(meshing::mesh_stats(mesh)) << "\n";
}

CLI::App* add_kind(CLI::App* parent, const std::string& name, const std::string& help,
                   std::shared_ptr<Common> common, const std::string& outputs) {
  auto* cmd = parent->add_subcommand(name, help);
  cmd->add_option("-o,--output", common->output, "Output file: " + outputs)->required();
  if (outputs.find(".ply") != std::string::npos)
    cmd->add_flag("--ascii", common->ascii, "Write PLY as text (default: binary little-endian)");
  return cmd;
}

std::pair<int, int> image_size(const std::string& text, const std::string& example) {
  return parse_size(text, "--size", 1, 32768, example);
}

void register_terrain(CLI::App* fractal) {
  struct Options {
    Common common;
    int size = 257;
    double hurst = 0.8, sigma = 0.5, frequency = 0.5;
    std::uint64_t seed = 1;
    std::string method = "diamond-square", scale = "1,1,1", window = "-1,-1,1,1";
    int octaves = 0;
    bool quads = false;
    bool hillshade = false;
    visibility::HillshadeOptions relief;
  };
  auto o = std::make_shared<Options>();
  auto common = std::shared_ptr<Common>(o, &o->common);
  auto* cmd =
      add_kind(fractal, "terrain",
               "Fractional Brownian terrain: a mesh, or the heightfield as a 16-bit PNG/TIFF "
               "or a float EXR",
               common, ".obj .off .ply .stl mesh, or .png .tif .exr heightfield");
  cmd->add_option("--size", o->size, "N x N samples (diamond-square: 2^k + 1)")
      ->capture_default_str();
  cmd->add_option("--hurst", o->hurst, "Hurst exponent H in (0, 1): variogram ~ lag^(2H)")
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "Random seed (same seed, same terrain)")
      ->capture_default_str();
  cmd->add_option("--method", o->method, "diamond-square or noise (octaves of gradient noise)")
      ->capture_default_str();
  cmd->add_option("--sigma", o->sigma, "Height difference across the terrain (std. dev.)")
      ->capture_default_str();
  cmd->add_option("--scale", o->scale, "Sx,Sy,Sz: terrain over [-Sx, Sx] x [-Sy, Sy], z times Sz")
      ->capture_default_str();
  cmd->add_option("--frequency", o->frequency, "noise: octave 0 cycles per unit")
      ->capture_default_str();
  cmd->add_option("--octaves", o->octaves, "noise: octaves (0: as many as the samples resolve)")
      ->capture_default_str();
  cmd->add_flag("--quads", o->quads, "One quad per cell instead of two triangles");
  cmd->add_flag("--hillshade", o->hillshade,
                "Write the terrain's shaded relief (as `sightline hillshade`, north up, cells "
                "and heights in world units) to the image instead of its heights");
  cmd->add_option("--azimuth", o->relief.azimuth,
                  "--hillshade: the sun's azimuth, degrees clockwise from north")
      ->capture_default_str();
  cmd->add_option("--altitude", o->relief.altitude,
                  "--hillshade: the sun's altitude above the horizon, degrees")
      ->capture_default_str();
  auto* window =
      cmd->add_option("--window", o->window, "noise: x0,y0,x1,y1, the part of the plane sampled")
          ->capture_default_str();
  cmd->callback([o, window] {
    const Output out = output_kind(o->common.output, true, true, false, "terrain");
    fractals::TerrainOptions t;
    t.size = o->size;
    t.fbm = {o->hurst, o->sigma, o->seed};
    t.scale = parse_vec3(o->scale, "--scale");
    t.frequency = o->frequency;
    t.octaves = o->octaves;
    t.quads = o->quads;
    if (o->method == "diamond-square")
      t.method = fractals::TerrainMethod::diamond_square;
    else if (o->method == "noise")
      t.method = fractals::TerrainMethod::noise;
    else
      throw core::InputError("--method " + o->method + ": use diamond-square or noise");
    if (window->count() > 0 || t.method == fractals::TerrainMethod::noise) {
      const auto w = parse_numbers(o->window, "--window", 4, "-1,-1,1,1");
      t.window = fractals::Window{{w[0], w[1]}, {w[2], w[3]}};
    }
    const std::string what = "fractal terrain --size " + std::to_string(o->size);
    if (o->hillshade && out == Output::mesh)
      throw core::InputError("--hillshade writes an image; give -o relief.png (.tif, .exr)");
    if (o->hillshade && t.scale.x != t.scale.y)
      throw core::InputError("--hillshade --scale " + o->scale +
                             ": the relief needs square cells; give Sx = Sy");
    if (out == Output::mesh) {
      write_mesh_reporting(fractals::terrain_mesh(t, what), o->common);
      return;
    }
    fractals::check_terrain(t, what, fractals::TerrainOutput::heightfield);
    fractals::TerrainHeights heights = fractals::terrain_heights(t);
    for (float& v : heights.heights.values) v = float(v * t.scale.z);
    if (o->hillshade) {
      visibility::HillshadeOptions relief = o->relief;
      relief.north = visibility::North::top;
      relief.cell_size = 2.0 * t.scale.x / (heights.heights.width - 1);
      meshing::RasterWriteOptions write;
      if (core::lower_extension(o->common.output) != ".exr")
        write.format = meshing::SampleFormat::uint8;
      meshing::write_raster(visibility::hillshade(heights.heights, relief), o->common.output,
                            write);
      return;
    }
    meshing::write_heightfield(heights.heights, o->common.output);
  });
}

void register_clouds(CLI::App* fractal) {
  struct Options {
    Common common;
    std::string size = "768x512", window = "-1.5,-1,1.5,1";
    fractals::CloudOptions clouds;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = add_kind(fractal, "clouds", "Clouds: thresholded 2D fBm as an image",
                       std::shared_ptr<Common>(o, &o->common), ".png .exr .tif");
  cmd->add_option("--size", o->size, "Image WxH pixels")->capture_default_str();
  cmd->add_option("--window", o->window, "x0,y0,x1,y1 of the plane")->capture_default_str();
  cmd->add_option("--hurst", o->clouds.noise.fbm.hurst, "Hurst exponent in (0, 1)")
      ->capture_default_str();
  cmd->add_option("--seed", o->clouds.noise.fbm.seed, "Random seed")->capture_default_str();
  cmd->add_option("--frequency", o->clouds.noise.frequency, "Octave 0 cycles per unit")
      ->capture_default_str();
  cmd->add_option("--threshold", o->clouds.threshold, "Cover threshold, in standard deviations")
      ->capture_default_str();
  cmd->add_option("--softness", o->clouds.softness, "Half-width of the soft edge, std. dev.")
      ->capture_default_str();
  cmd->callback([o] {
    output_kind(o->common.output, false, true, false, "clouds");
    const auto [w, h] = image_size(o->size, "768x512");
    const auto v = parse_numbers(o->window, "--window", 4, "-1.5,-1,1.5,1");
    core::check_memory("fractal clouds --size " + o->size, fractals::clouds_bytes(w, h));
    meshing::write_raster(fractals::clouds(o->clouds, {{v[0], v[1]}, {v[2], v[3]}}, w, h),
                          o->common.output);
  });
}

fractals::Palette parse_palette(const std::string& name) {
  if (name == "ultra") return fractals::Palette::ultra;
  if (name == "fire") return fractals::Palette::fire;
  if (name == "gray") return fractals::Palette::gray;
  throw core::InputError("--palette " + name + ": use ultra, fire or gray");
}

enum class EscapeSet { mandelbrot, julia };

void register_escape(CLI::App* fractal, EscapeSet set) {
  const bool is_julia = set == EscapeSet::julia;
  struct Options {
    Common common;
    std::string size = "1024x768", center, c = "-0.8,0.156", palette = "ultra", method = "escape";
    double scale = 2.6;
    fractals::EscapeOptions escape;
    bool raw = false;
    std::size_t points = 2'000'000;
    std::uint64_t seed = 1;
    int hits = 4;
  };
  auto o = std::make_shared<Options>();
  o->center = is_julia ? "0,0" : "-0.6,0";
  const std::string kind = is_julia ? "julia" : "mandelbrot";
  auto* cmd = add_kind(fractal, kind,
                       is_julia ? "The Julia set of z^2 + c: escape time or inverse iteration"
                                : "The Mandelbrot set by escape time with smooth colouring",
                       std::shared_ptr<Common>(o, &o->common), ".png .exr .tif");
  cmd->add_option("--center", o->center, "Window centre re,im")->capture_default_str();
  cmd->add_option("--scale", o->scale, "Window height in the complex plane")->capture_default_str();
  cmd->add_option("--size", o->size, "Image WxH pixels")->capture_default_str();
  cmd->add_option("--iterations", o->escape.max_iterations, "Escape-time iteration limit")
      ->capture_default_str();
  cmd->add_option("--bailout", o->escape.bailout, "Escape radius (at least 2)")
      ->capture_default_str();
  cmd->add_option("--palette", o->palette, "ultra, fire or gray")->capture_default_str();
  cmd->add_flag("--raw", o->raw, "Write the smooth escape values (one channel, -1 inside)");
  if (is_julia) {
    cmd->add_option("--c", o->c, "The parameter c = re,im")->capture_default_str();
    cmd->add_option("--method", o->method, "escape (time) or inverse (iteration)")
        ->capture_default_str();
    cmd->add_option("--points", o->points, "inverse: most points (the backward orbit's length)")
        ->capture_default_str();
    cmd->add_option("--seed", o->seed, "inverse: random seed (with --hits 0)")
        ->capture_default_str();
    cmd->add_option("--hits", o->hits,
                    "inverse: points per pixel of the modified inverse iteration (0: random "
                    "inverse iteration of --points points)")
        ->capture_default_str();
  }
  cmd->callback([o, is_julia, kind] {
    output_kind(o->common.output, false, true, false, kind);
    if (o->raw && core::lower_extension(o->common.output) == ".png")
      throw core::InputError(o->common.output + ": --raw writes float samples; use .exr or .tif");
    const auto [w, h] = image_size(o->size, "1920x1080");
    const fractals::PlaneView view{parse_vec2(o->center, "--center"), o->scale, w, h};
    fractals::check_plane_view(view);
    const glm::dvec2 c = parse_vec2(o->c, "--c");
    const fractals::Palette palette = parse_palette(o->palette);
    core::check_memory("fractal " + kind + " --size " + o->size, fractals::escape_time_bytes(w, h));
    if (is_julia && o->method == "inverse") {
      if (o->raw) throw core::InputError("--raw needs --method escape");
      core::check_memory("fractal julia --points " + std::to_string(o->points),
                         fractals::point_set_bytes(double(o->points)));
      const auto points =
          o->hits > 0 ? fractals::julia_modified_inverse_iteration(c, view, o->hits, o->points)
                      : fractals::julia_inverse_iteration(c, {o->points, o->seed});
      meshing::write_raster(
          fractals::ink_image(fractals::point_density(points, view), {0.01, 0.03, 0.12}),
          o->common.output);
      return;
    }
    if (is_julia && o->method != "escape")
      throw core::InputError("--method " + o->method + ": use escape or inverse");
    const meshing::Raster escape =
        is_julia ? fractals::julia(c, view, o->escape) : fractals::mandelbrot(view, o->escape);
    if (o->raw) {
      meshing::RasterWriteOptions raw;
      raw.format = meshing::SampleFormat::float32;
      meshing::write_raster(escape, o->common.output, raw);
    } else {
      meshing::write_raster(fractals::colorize_escape(escape, palette), o->common.output);
    }
  });
}

void register_self_similar(CLI::App* fractal) {
  // The Sierpinski gasket: a flat mesh or a figure.
  {
    struct Options {
      Common common;
      int depth = 6;
    };
    auto o = std::make_shared<Options>();
    auto* cmd = add_kind(fractal, "sierpinski", "The Sierpinski gasket: 3^depth triangles",
                         std::shared_ptr<Common>(o, &o->common), ".obj .off .ply .stl, .svg .png");
    cmd->add_option("--depth", o->depth, "Levels of subdivision (0..13)")->capture_default_str();
    cmd->callback([o] {
      const Output out = output_kind(o->common.output, true, false, true, "sierpinski");
      const std::string what = "fractal sierpinski --depth " + std::to_string(o->depth);
      if (out == Output::mesh) {
        write_mesh_reporting(fractals::budgeted_gasket(o->depth, what), o->common);
        return;
      }
      core::check_memory(what, fractals::gasket_figure_bytes(o->depth));
      std::vector<std::vector<glm::dvec2>> shapes;
      for (const auto& t : fractals::sierpinski_gasket(o->depth))
        shapes.push_back({t[0], t[1], t[2]});
      visibility::PlaneFigureOptions style;
      style.filled = true;
      visibility::write_figure(visibility::plane_figure(shapes, style), o->common.output);
    });
  }
  {
    struct Options {
      Common common;
      int depth = 4;
    };
    auto o = std::make_shared<Options>();
    auto* cmd = add_kind(fractal, "sierpinski-tetrahedron",
                         "The Sierpinski tetrahedron: 4^depth tetrahedra as one polyhedron",
                         std::shared_ptr<Common>(o, &o->common), ".obj .off .ply .stl");
    cmd->add_option("--depth", o->depth, "Levels of subdivision (0..10)")->capture_default_str();
    cmd->callback([o] {
      output_kind(o->common.output, true, false, false, "sierpinski-tetrahedron");
      write_mesh_reporting(
          fractals::budgeted_tetrahedron(
              o->depth, "fractal sierpinski-tetrahedron --depth " + std::to_string(o->depth)),
          o->common);
    });
  }
  // The Koch curve and snowflake.
  for (const bool snowflake : {false, true}) {
    struct Options {
      Common common;
      int depth = 5;
    };
    auto o = std::make_shared<Options>();
    const std::string kind = snowflake ? "snowflake" : "koch";
    auto* cmd = add_kind(fractal, kind,
                         snowflake ? "The Koch snowflake: a closed polygon of 3 * 4^depth sides"
                                   : "The Koch curve: 4^depth segments",
                         std::shared_ptr<Common>(o, &o->common),
                         snowflake ? ".svg .png, or a one-face mesh .obj .off .ply" : ".svg .png");
    cmd->add_option("--depth", o->depth, "Levels (0..12)")->capture_default_str();
    cmd->callback([o, snowflake, kind] {
      const Output out = output_kind(o->common.output, snowflake, false, true, kind);
      const std::string what = "fractal " + kind + " --depth " + std::to_string(o->depth);
      if (out == Output::mesh) {
        if (core::lower_extension(o->common.output) == ".stl") {
          throw core::InputError(o->common.output +
                                 ": STL holds triangles; write the snowflake as .obj, "
                                 ".off or .ply");
        }
        write_mesh_reporting(fractals::budgeted_snowflake(o->depth, what), o->common);
        return;
      }
      core::check_memory(what, fractals::koch_bytes(o->depth));
      const auto points =
          snowflake ? fractals::koch_snowflake(o->depth) : fractals::koch_curve(o->depth);
      visibility::PlaneFigureOptions style;
      style.closed = snowflake;
      visibility::write_figure(visibility::plane_figure({points}, style), o->common.output);
    });
  }
  // The tree.
  {
    struct Options {
      Common common;
      fractals::TreeOptions tree;
    };
    auto o = std::make_shared<Options>();
    auto* cmd = add_kind(fractal, "tree", "A 3D fractal tree of tapered prisms, one polyhedron",
                         std::shared_ptr<Common>(o, &o->common), ".obj .off .ply .stl");
    auto& t = o->tree;
    cmd->add_option("--depth", t.depth, "Levels of branching")->capture_default_str();
    cmd->add_option("--branches", t.branches, "Children per branch (1..8)")->capture_default_str();
    cmd->add_option("--angle", t.angle, "Lean of each child, degrees")->capture_default_str();
    cmd->add_option("--length-ratio", t.length_ratio, "Child length / parent length")
        ->capture_default_str();
    cmd->add_option("--radius-ratio", t.radius_ratio, "Taper of each branch")
        ->capture_default_str();
    cmd->add_option("--twist", t.twist, "Turn of the children per level, degrees")
        ->capture_default_str();
    cmd->add_option("--sides", t.sides, "Sides of each prism (3..32)")->capture_default_str();
    cmd->callback([o] {
      output_kind(o->common.output, true, false, false, "tree");
      write_mesh_reporting(
          fractals::budgeted_tree(o->tree, "fractal tree --depth " + std::to_string(o->tree.depth)),
          o->common);
    });
  }
}

void register_ifs(CLI::App* fractal) {
  struct Options {
    Common common;
    std::vector<std::string> maps;
    std::string method = "random", size = "600x800";
    std::size_t points = 2'000'000;
    int depth = 10;
    std::uint64_t seed = 1;
  };
  auto o = std::make_shared<Options>();
  auto* cmd =
      add_kind(fractal, "ifs", "An iterated function system (default: Barnsley's fern) as an image",
               std::shared_ptr<Common>(o, &o->common), ".png .exr .tif");
  cmd->add_option("--map", o->maps,
                  "An affine map a,b,c,d,e,f,p: (x, y) -> (a x + b y + e, c x + d y + f) with "
                  "probability p; repeat for each map");
  cmd->add_option("--method", o->method, "random (the chaos game) or deterministic")
      ->capture_default_str();
  cmd->add_option("--points", o->points, "random: points")->capture_default_str();
  cmd->add_option("--depth", o->depth, "deterministic: levels (maps^depth points)")
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "random: seed")->capture_default_str();
  cmd->add_option("--size", o->size, "Image WxH pixels")->capture_default_str();
  cmd->callback([o] {
    output_kind(o->common.output, false, true, false, "ifs");
    const auto [w, h] = image_size(o->size, "600x800");
    fractals::Ifs ifs = fractals::barnsley_fern();
    if (!o->maps.empty()) {
      ifs.maps.clear();
      for (const auto& text : o->maps) {
        const auto v = parse_numbers(text, "--map", 7, "0.5,0,0,0.5,0,0,0.33");
        ifs.maps.push_back({v[0], v[1], v[2], v[3], v[4], v[5], v[6]});
      }
    }
    fractals::check_ifs(ifs);
    std::vector<glm::dvec2> points;
    if (o->method == "random") {
      core::check_memory("fractal ifs --points " + std::to_string(o->points),
                         fractals::point_set_bytes(double(o->points)));
      points = fractals::ifs_random(ifs, o->points, o->seed);
    } else if (o->method == "deterministic") {
      core::check_memory("fractal ifs --depth " + std::to_string(o->depth),
                         fractals::ifs_deterministic_bytes(ifs.maps.size(), o->depth));
      points = fractals::ifs_deterministic(ifs, o->depth);
    } else {
      throw core::InputError("--method " + o->method + ": use random or deterministic");
    }
    // The window: the attractor's bounding box with a margin, aspect kept.
    const auto [lo, hi] = fractals::bounding_box(points);
    const glm::dvec2 extent = glm::max(hi - lo, glm::dvec2(1e-9));
    const double height = 1.08 * std::max(extent.y, extent.x * h / w);
    const fractals::PlaneView view{0.5 * (lo + hi), height, w, h};
    meshing::write_raster(fractals::ink_image(fractals::point_density(points, view)),
                          o->common.output);
  });
}

}  // namespace

void register_fractal(CLI::App& app) {
  auto* fractal = app.add_subcommand("fractal", "Generate fractal meshes and images");
  fractal->require_subcommand(1);
  register_terrain(fractal);
  register_clouds(fractal);
  register_escape(fractal, EscapeSet::mandelbrot);
  register_escape(fractal, EscapeSet::julia);
  register_self_similar(fractal);
  register_ifs(fractal);
  const std::map<std::string, std::vector<std::string>> examples = {
      {"terrain",
       {"sightline fractal terrain --size 513 --hurst 0.8 --seed 7 -o terrain.ply",
        "sightline fractal terrain --method noise --size 513 --scale 1,1,0.3 -o hills.ply",
        "sightline render hills.ply --sun -1,-1,2,1,0.9,0.8 --eye 2,-3,1.6 -o hills.png"}},
      {"clouds",
       {"sightline fractal clouds -o clouds.png",
        "sightline fractal clouds --hurst 0.7 --threshold 0 --seed 3 -o cover.exr"}},
      {"mandelbrot",
       {"sightline fractal mandelbrot -o mandelbrot.png",
        "sightline fractal mandelbrot --center -0.7453,0.1127 --scale 0.01 --palette fire -o "
        "seahorse.png"}},
      {"julia",
       {"sightline fractal julia --c -0.8,0.156 -o julia.png",
        "sightline fractal julia --c -0.123,0.745 --method inverse -o rabbit.png"}},
      {"sierpinski",
       {"sightline fractal sierpinski --depth 6 -o gasket.svg",
        "sightline fractal sierpinski --depth 8 -o gasket.ply"}},
      {"sierpinski-tetrahedron",
       {"sightline fractal sierpinski-tetrahedron --depth 4 -o tetrahedron.obj",
        "sightline hlr tetrahedron.obj --hidden dashed -o tetrahedron.svg"}},
      {"koch",
       {"sightline fractal koch --depth 5 -o koch.svg",
        "sightline fractal koch --depth 7 -o koch.png"}},
      {"snowflake",
       {"sightline fractal snowflake --depth 4 -o snowflake.svg",
        "sightline fractal snowflake --depth 3 -o snowflake.obj"}},
      {"tree",
       {"sightline fractal tree --depth 6 -o tree.ply",
        "sightline fractal tree --branches 2 --angle 25 --depth 8 -o tree.obj",
        "sightline render tree.obj --eye 4,-6,3 -o tree.png"}},
      {"ifs",
       {"sightline fractal ifs -o fern.png",
        "sightline fractal ifs --method deterministic --depth 12 -o fern_levels.png"}},
  };
  set_examples(fractal, examples.at("terrain"));
  for (CLI::App* kind : fractal->get_subcommands([](CLI::App*) { return true; }))
    set_examples(kind, examples.at(kind->get_name()));
}

}  // namespace sightline::apps
