// sightline render INPUT -o OUT.png: a shaded image of a mesh, a surface
// file, a Bezier patch file, a heightfield or the teapot, by a chosen
// hidden-surface solver, lit with ambient and diffuse light.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "apps/camera_options.h"
#include "apps/commands.h"
#include "apps/help.h"
#include "apps/option_values.h"
#include "core/input_error.h"
#include "core/input_file.h"
#include "core/memory_budget.h"
#include "meshing/raster.h"
#include "meshing/raster_crop.h"
#include "scene/compose.h"
#include "scene/input_scene.h"
#include "visibility/render.h"

namespace sightline::apps {

namespace {

using core::InputError;

struct RenderCommand {
  std::string input;
  std::string output;
  bool teapot = false;
  std::string grid;
  std::string solver = "zbuffer";
  std::vector<std::string> lights, suns;
  std::string ambient = "0.15";
  std::string colour = "0.8,0.8,0.8";
  std::string attenuation = "1,0,0";
  std::string background = "1,1,1";
  std::string shading = "gouraud";
  std::string ids;
  int bits = 0;
  int antialias = 0;  // the solver's default
  bool sky = false;
  bool shadows = false;
  std::string ramp;
  std::string crop;
  int zoom = 1;
  double haze = 0.0;
  bool stats = false;
  CameraOptions camera;
  CLI::Option* ambient_given = nullptr;
  CLI::Option* colour_given = nullptr;
  CLI::Option* solver_given = nullptr;
};

// Splits "a,b,c" into numbers: 1 or 3 (a grey or an RGB colour), 3 or 6 (a
// light: position or direction, then an optional RGB intensity).
std::vector<double> numbers(const std::string& text, const std::string& option, std::size_t fewer,
                            std::size_t more, const std::string& example) {
  const auto fields = static_cast<std::size_t>(std::count(text.begin(), text.end(), ',')) + 1;
  if (fields != fewer && fields != more)
    throw core::InputError(option + " " + text + ": expected " + std::to_string(fewer) + " or " +
                           std::to_string(more) + " numbers separated by commas, such as " +
                           example);
  return parse_numbers(text, option, fields, example);
}

glm::dvec3 colour_option(const std::string& text, const std::string& option) {
  const auto v = numbers(text, option, 1, 3, "0.8 or 0.9,0.7,0.2");
  const glm::dvec3 c = v.size() == 1 ? glm::dvec3(v[0]) : glm::dvec3(v[0], v[1], v[2]);
  if (glm::any(glm::lessThan(c, glm::dvec3(0.0))))
    throw core::InputError(option + " " + text + ": colour values must not be negative");
  return c;
}

enum class LightKind { point, sun };

visibility::Light light_option(const std::string& text, const std::string& option, LightKind kind) {
  const bool directional = kind == LightKind::sun;
  const auto v = numbers(text, option, 3, 6,
                         directional ? "1,-1,2 or 1,-1,2,1,0.9,0.8" : "3,-4,5 or 3,-4,5,1,0.9,0.8");
  visibility::Light light;
  light.directional = directional;
  (directional ? light.direction : light.position) = glm::dvec3(v[0], v[1], v[2]);
  if (v.size() == 6) light.intensity = glm::dvec3(v[3], v[4], v[5]);
  if (directional && light.direction == glm::dvec3(0.0))
    throw core::InputError(option + " " + text +
                           ": the direction toward the light must not be zero");
  if (glm::any(glm::lessThan(light.intensity, glm::dvec3(0.0))))
    throw core::InputError(option + " " + text + ": light intensities must not be negative");
  return light;
}

// The shading of the scene file's lights, with the command line's over them:
// --ambient replaces its ambient level, any --light or --sun its lights;
// --color is the material of the objects that have none of their own (with
// --ramp, the colour the ramp's is multiplied by: white unless given). The
// scene's render options give the sky and haze that the command line does
// not.
visibility::ShadingOptions shading_options(const RenderCommand& c, const scene::Lights& file,
                                           const scene::RenderOptions& render) {
  visibility::ShadingOptions s;
  s.ambient = c.ambient_given->count() > 0 || !file.ambient ? colour_option(c.ambient, "--ambient")
                                                            : *file.ambient;
  s.material.k_a = s.material.k_d = c.colour_given->count() > 0 || c.ramp.empty()
                                        ? colour_option(c.colour, "--color")
                                        : glm::dvec3(1.0);
  s.background = colour_option(c.background, "--background");
  const auto a = parse_numbers(c.attenuation, "--attenuation", 3, "1,0.1,0.01");
  if (a[0] < 0.0 || a[1] < 0.0 || a[2] < 0.0 || a[0] + a[1] + a[2] <= 0.0)
    throw core::InputError("--attenuation " + c.attenuation +
                           ": c1, c2, c3 must not be negative and not all zero");
  s.model =
      c.shading == "flat" ? visibility::ShadingModel::flat : visibility::ShadingModel::gouraud;
  for (const auto& l : c.lights) {
    s.lights.push_back(light_option(l, "--light", LightKind::point));
    s.lights.back().attenuation = {a[0], a[1], a[2]};
  }
  for (const auto& l : c.suns) s.lights.push_back(light_option(l, "--sun", LightKind::sun));
  if (s.lights.empty()) s.lights = file.lights;
  if (c.sky)
    s.sky = visibility::Sky{};
  else
    s.sky = render.sky;
  s.haze = c.haze > 0.0 ? c.haze : render.haze.value_or(0.0);
  s.shadows = c.shadows || file.shadows;
  if (c.ramp == "terrain") s.material.ramp = visibility::terrain_ramp();
  return s;
}

std::string fixed(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.1f", value);
  return buffer;
}

void run(const RenderCommand& c) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  meshing::check_raster_path(c.output);
  if (!c.ids.empty()) {
    meshing::check_raster_path(c.ids);
    if (core::lower_extension(c.ids) == ".png")
      throw core::InputError("--ids " + c.ids +
                             ": face ids and depths need a float image; use .exr or .tif");
  }
  if (c.teapot && !c.input.empty())
    throw core::InputError("give either INPUT or --teapot, not both");
  const std::string extension = core::lower_extension(c.output);
  if ((c.bits == 32 && extension == ".png") || (c.bits == 8 && extension == ".exr"))
    throw core::InputError(
        "--bits " + std::to_string(c.bits) + ": " + extension +
        " files hold 8 or 16 bits (PNG) or 16 or 32 (EXR); TIFF holds all three");
  auto [scene, source] = scene::input_scene(c.input);
  const auto solver = visibility::find_solver(
      c.solver_given->count() > 0 ? c.solver : scene.render.solver.value_or(c.solver));
  if (!solver) throw core::InputError("--solver " + c.solver + ": unknown solver");
  if (!c.grid.empty()) scene::set_tessellation(scene, grid_options(c.grid));
  const visibility::ShadingOptions shading = shading_options(c, scene.lights, scene.render);
  const auto [placed, view] = place_and_view(scene, source, c.camera);
  const double pixels = double(view.camera.width) * view.camera.height;
  if (pixels > double(meshing::kMaxRasterPixels))
    throw core::InputError("--size " + std::to_string(view.camera.width) + "x" +
                           std::to_string(view.camera.height) + ": " + fixed(pixels / 1e6) +
                           " megapixels; images are limited to " +
                           std::to_string(meshing::kMaxRasterPixels) + " pixels");
  // The window of --crop, checked before any work.
  meshing::RasterWindow window{0, 0, view.camera.width, view.camera.height};
  if (!c.crop.empty()) {
    const auto v = parse_numbers(c.crop, "--crop", 4, "100,80,64,48");
    for (double x : v)
      if (x != std::floor(x) || std::abs(x) > 1e9)
        throw core::InputError("--crop " + c.crop + ": expected four whole numbers X,Y,W,H");
    window = {int(v[0]), int(v[1]), int(v[2]), int(v[3])};
    const std::string problem =
        meshing::window_problem(window, view.camera.width, view.camera.height);
    if (!problem.empty()) throw core::InputError("--crop " + c.crop + ": " + problem);
  }
  const int s =
      c.antialias > 0 ? c.antialias : scene.render.antialias.value_or(solver->default_antialias);
  core::check_memory("render --size " + std::to_string(view.camera.width) + "x" +
                         std::to_string(view.camera.height) +
                         (s > 1 ? " --antialias " + std::to_string(s) : std::string()),
                     visibility::rendering_bytes(view.camera.width * s, view.camera.height * s));
  const scene::Composition composed = scene::compose(placed, &view);
  const meshing::Polyhedron& mesh = *composed.world.mesh;
  if (mesh.n_faces() >= (std::size_t{1} << 24) && !c.ids.empty())
    throw core::InputError("--ids: " + std::to_string(mesh.n_faces()) +
                           " faces; a float image holds face ids exactly only below 16777216");
  const auto loaded = clock::now();

  const visibility::Rendering r = visibility::render(composed.world, view, *solver, shading, s);
  // The A-buffer keeps fragments; its subsamples are made only when asked for.
  const visibility::VisibilityBuffer& buffer =
      solver->fragments && s > 1 && !c.ids.empty()
          ? visibility::subsample_buffer(r.scene, r.fragments)
          : r.buffer;
  const auto rendered = clock::now();
  if (!c.ids.empty()) {
    meshing::RasterWriteOptions raw;
    raw.format = meshing::SampleFormat::float32;
    raw.encode_srgb = false;
    raw.description =
        "sightline visibility buffer: channel 0 face id (-1 none), channel 1 "
        "distance from the eye along the view axis";
    meshing::write_raster(visibility::face_depth_image(r.scene, buffer), c.ids, raw);
  }
  meshing::RasterWriteOptions format;
  format.format = c.bits == 8    ? meshing::SampleFormat::uint8
                  : c.bits == 16 ? meshing::SampleFormat::uint16
                  : c.bits == 32 ? meshing::SampleFormat::float32
                                 : meshing::SampleFormat::automatic;
  if (c.bits == 16 && core::lower_extension(c.output) == ".exr")
    format.format = meshing::SampleFormat::automatic;  // half
  if (!c.crop.empty() || c.zoom > 1) {
    meshing::write_raster(meshing::crop(r.image, window, c.zoom), c.output, format);
  } else {
    meshing::write_raster(r.image, c.output, format);
  }
  const auto end = clock::now();

  if (c.stats) {
    auto ms = [](auto from, auto to) {
      return std::chrono::duration<double, std::milli>(to - from).count();
    };
    std::ostringstream line;
    line << "sightline render: solver=" << solver->name << " objects=" << composed.objects
         << " objects_culled=" << composed.objects_culled << " faces=" << mesh.n_faces()
         << " triangles=" << r.scene.triangles.size() << " culled=" << r.scene.culled_faces
         << " size=" << view.camera.width << "x" << view.camera.height << " antialias=" << s;
    line << " covered_px=" << visibility::covered_pixels(r);
    for (const auto& [key, value] : r.stats.work) line << " " << key << "=" << value;
    line << " load_ms=" << fixed(ms(start, loaded)) << " project_ms=" << fixed(r.project_ms)
         << " build_ms=" << fixed(r.stats.build_ms) << " solve_ms=" << fixed(r.solve_ms)
         << " shade_ms=" << fixed(r.shade_ms);
    if (shading.shadows)
      line << " shadow_rays=" << r.shading.shadow_rays
           << " shadow_build_ms=" << fixed(r.shading.shadow_build_ms);
    line << " write_ms=" << fixed(ms(rendered, end)) << " total_ms=" << fixed(ms(start, end));
    std::cerr << line.str() << "\n";
  }
}

}  // namespace

void register_render(CLI::App& app) {
  auto c = std::make_shared<RenderCommand>();
  auto* cmd = app.add_subcommand(
      "render",
      "Shaded image (.png 8-bit, .exr, .tif) of a scene file (.json with \"objects\"), a mesh "
      "file (.obj .off .ply .stl), a surface file (.json), Bezier patches (.bpt), a heightfield "
      "image or --teapot, by a chosen hidden-surface solver. Options given here override the "
      "scene file's.");
  cmd->add_option("INPUT", c->input, "Scene, mesh, surface, Bezier patch or heightfield file");
  set_examples(cmd,
               {"sightline render --teapot --shading flat --color 0.9,0.5,0.2 -o teapot.png",
                "sightline render out/scenes/composed.json --solver warnock --stats -o scene.png",
                "sightline render out/terrain.obj --sun -1,-1,2,1,0.9,0.8 --bits 32 -o "
                "terrain.exr"});
  cmd->add_option("-o,--output", c->output, "Output image: .png, .exr, .tif")->required();
  cmd->add_flag("--teapot", c->teapot, "Render the built-in Utah teapot (the default)");
  cmd->add_option("--grid", c->grid, "UxV cells per patch when tessellating (default 8x8)");
  std::vector<std::string> names;
  std::string solver_help = "Hidden-surface solver:";
  for (const auto& s : visibility::hidden_surface_solvers()) {
    names.emplace_back(s.name);
    solver_help += "\n  " + std::string(s.name) + ": " + std::string(s.summary);
  }
  c->solver_given = cmd->add_option("--solver", c->solver, solver_help)
                        ->check(CLI::IsMember(names))
                        ->capture_default_str();
  cmd->add_option("--light", c->lights,
                  "Point light x,y,z (world), optionally with an RGB intensity: x,y,z,r,g,b "
                  "(repeatable)");
  cmd->add_option("--sun", c->suns,
                  "Directional light from the direction x,y,z, optionally x,y,z,r,g,b "
                  "(repeatable; default: one from over the viewer's left shoulder)");
  c->ambient_given =
      cmd->add_option("--ambient", c->ambient, "Ambient light I_a: a grey level or r,g,b")
          ->capture_default_str();
  c->colour_given =
      cmd->add_option("--color", c->colour, "Surface reflectance k_a = k_d: grey or r,g,b")
          ->capture_default_str();
  cmd->add_option("--attenuation", c->attenuation,
                  "Attenuation c1,c2,c3 of the --light lights: f = min(1, 1/(c1 + c2 d + c3 d^2))")
      ->capture_default_str();
  cmd->add_option("--background", c->background, "Background colour: grey or r,g,b")
      ->capture_default_str();
  cmd->add_option("--shading", c->shading, "flat (per face) or gouraud (per vertex)")
      ->check(CLI::IsMember({"flat", "gouraud"}))
      ->capture_default_str();
  cmd->add_flag("--sky", c->sky,
                "A sky behind the scene instead of --background: graded from a pale horizon to "
                "a blue zenith by the elevation of each pixel's ray");
  cmd->add_option("--haze", c->haze,
                  "Aerial perspective: colours blend toward the horizon (the sky's, or the "
                  "background) by 1 - exp(-distance / D), D in world units")
      ->check(CLI::Range(1e-9, 1e12));
  cmd->add_option("--antialias", c->antialias,
                  "S x S subsamples a pixel, each pixel the mean of its subsamples in linear "
                  "light: the A-buffer's coverage masks (default 4), supersampling for the "
                  "other solvers (the image rendered at S times its size; default 1); --ids "
                  "then holds the subsamples")
      ->check(CLI::Range(1, visibility::kMaxAntialias));
  cmd->add_flag("--shadows", c->shadows,
                "Shadows: a point is lit by a light only if a shadow ray to it meets nothing "
                "(a face turned away from a light is in its own shadow)");
  cmd->add_option("--ramp", c->ramp,
                  "Colour the surface by a ramp: terrain (water, sand, grass, rock, snow over "
                  "the height range), times --color")
      ->check(CLI::IsMember({"terrain"}));
  cmd->add_option("--crop", c->crop,
                  "Write only the window X,Y,W,H of the image (pixels from the top left)");
  cmd->add_option("--zoom", c->zoom,
                  "Enlarge what is written N times by repeating each pixel, to see the pixels")
      ->check(CLI::Range(1, meshing::kMaxZoom));
  cmd->add_option("--bits", c->bits,
                  "Bits per sample: 8 or 16 (PNG, TIFF), 16 (half) or 32 (float; EXR, TIFF); "
                  "default 8 for PNG and TIFF, 16 for EXR")
      ->check(CLI::IsMember({8, 16, 32}));
  cmd->add_option("--ids", c->ids,
                  "Also write the visibility buffer (face id, distance) as a float .exr or .tif");
  cmd->add_flag("--stats", c->stats,
                "Print the solver's work and timings on stderr as one line of key=value pairs");
  add_camera_options(*cmd, c->camera);
  cmd->callback([c] { run(*c); });
}

}  // namespace sightline::apps
