#include "apps/program.h"

#include <CLI/CLI.hpp>

#include "apps/commands.h"
#include "apps/help.h"
#include "apps/version.h"

namespace sightline::apps {

void register_program(CLI::App& app) {
  app.description(
      "sightline: spline and surface modeling with visible-line output.\n"
      "Run 'sightline SUBCOMMAND --help' for the options of each subcommand.");
  app.name("sightline");
  app.set_version_flag("--version",
                       "sightline " SIGHTLINE_VERSION " (git revision " SIGHTLINE_REVISION ")");
  app.require_subcommand(1);
  // --quiet is acted on by main before parsing (subcommands run while the
  // command line is parsed); declared here so that it is accepted anywhere.
  static const std::string quiet = "No progress on stderr (anywhere on the command line)";
  app.add_flag("-q,--quiet", quiet);
  app.fallthrough();
  register_demo(app);
  register_curve(app);
  register_plot(app);
  register_tessellate(app);
  register_hlr(app);
  register_fractal(app);
  register_render(app);
  register_hillshade(app);
  set_examples(&app, {"sightline demo", "sightline hlr --teapot -o teapot.svg",
                      "sightline render out/scenes/composed.json -o scene.png"});
}

void run_command(const std::vector<std::string>& arguments) {
  CLI::App app;
  register_program(app);
  std::vector<std::string> reversed(arguments.rbegin(), arguments.rend());  // as CLI11 takes them
  app.parse(reversed);
}

}  // namespace sightline::apps
