// sightline hillshade HEIGHTFIELD -o OUT.png: the GIS shaded relief of an
// elevation raster (visibility/hillshade.h), as gdaldem hillshade
// -compute_edges writes it; a summary on stderr.
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "apps/commands.h"
#include "apps/help.h"
#include "core/input_error.h"
#include "core/input_file.h"
#include "meshing/heightfield.h"
#include "meshing/raster.h"
#include "visibility/hillshade.h"

namespace sightline::apps {

namespace {

struct HillshadeCommand {
  std::string input;
  std::string output;
  std::string north = "bottom";
  visibility::HillshadeOptions options;
};

void run(const HillshadeCommand& c) {
  const auto start = std::chrono::steady_clock::now();
  meshing::check_raster_path(c.output);
  visibility::HillshadeOptions options = c.options;
  options.north = c.north == "top" ? visibility::North::top : visibility::North::bottom;
  const meshing::Raster heights = meshing::read_heightfield(c.input);
  const meshing::Raster relief = visibility::hillshade(heights, options);
  meshing::RasterWriteOptions write;
  const std::string ext = core::lower_extension(c.output);
  if (ext != ".exr") write.format = meshing::SampleFormat::uint8;
  meshing::write_raster(relief, c.output, write);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::cerr << "sightline hillshade: " << heights.width << "x" << heights.height
            << " azimuth=" << core::format_number(c.options.azimuth)
            << " altitude=" << core::format_number(c.options.altitude)
            << " z_factor=" << core::format_number(c.options.z_factor)
            << " cell_size=" << core::format_number(c.options.cell_size)
            << " total_ms=" << core::format_number(std::round(ms * 10.0) / 10.0) << "\n";
}

}  // namespace

void register_hillshade(CLI::App& app) {
  auto c = std::make_shared<HillshadeCommand>();
  auto* cmd = app.add_subcommand(
      "hillshade",
      "GIS shaded relief of an elevation raster (.png .exr .tif .tiff): Horn's slope and aspect "
      "under a sun, as gdaldem hillshade -compute_edges writes it (grey levels 1 to 255).");
  cmd->add_option("HEIGHTFIELD", c->input,
                  "Elevation raster: EXR and float TIFF as they are, "
                  "8- and 16-bit images in [0, 1] (or the range that "
                  "sightline recorded in them)")
      ->required();
  set_examples(cmd, {"sightline hillshade out/terrain_heightfield.png --z-factor 400 -o relief.png",
                     "sightline hillshade out/terrain_heightfield.png --z-factor 400 --north top "
                     "--azimuth 270 --altitude 30 -o relief_west.png"});
  cmd->add_option("-o,--output", c->output, "Output image: .png or .tif (8-bit), .exr")->required();
  cmd->add_option("--azimuth", c->options.azimuth,
                  "Direction of the sun, degrees clockwise from north")
      ->check(CLI::Range(-360.0, 720.0))
      ->capture_default_str();
  cmd->add_option("--altitude", c->options.altitude, "Height of the sun above the horizon, degrees")
      ->check(CLI::Range(0.0, 90.0))
      ->capture_default_str();
  cmd->add_option("--z-factor", c->options.z_factor, "Vertical exaggeration of the heights")
      ->check(CLI::Range(1e-12, 1e12))
      ->capture_default_str();
  cmd->add_option("--cell-size", c->options.cell_size,
                  "Ground distance between samples, in the heights' units (GDAL takes 1 for a "
                  "raster without georeferencing)")
      ->check(CLI::Range(1e-12, 1e12))
      ->capture_default_str();
  cmd->add_option("--north", c->north,
                  "Where north is: bottom (as gdaldem takes a raster without georeferencing, y "
                  "down the rows: azimuth 315 lights the lower left) or top (a map)")
      ->check(CLI::IsMember({"bottom", "top"}))
      ->capture_default_str();
  cmd->callback([c] { run(*c); });
}

}  // namespace sightline::apps
