// sightline: the command-line program. Registers the subcommands, turns bad
// input (core::InputError, a bad command line) into one line on stderr and
// exit status 2, and any other failure into exit status 1.
#include <iostream>

#include <CLI/CLI.hpp>

#include "apps/commands.h"
#include "apps/help.h"
#include "apps/version.h"
#include "core/input_error.h"

int main(int argc, char** argv) {
  CLI::App app{
      "sightline: spline and surface modeling with visible-line output.\n"
      "Run 'sightline SUBCOMMAND --help' for the options of each subcommand."};
  app.name("sightline");
  app.set_version_flag("--version",
                       "sightline " SIGHTLINE_VERSION " (git revision " SIGHTLINE_REVISION ")");
  app.require_subcommand(1);
  sightline::apps::register_demo(app);
  sightline::apps::register_curve(app);
  sightline::apps::register_plot(app);
  sightline::apps::register_tessellate(app);
  sightline::apps::register_hlr(app);
  sightline::apps::register_fractal(app);
  sightline::apps::register_render(app);
  sightline::apps::set_examples(&app, {"sightline demo", "sightline hlr --teapot -o teapot.svg",
                                       "sightline render out/scenes/composed.json -o scene.png"});
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& success) {  // --help, --version
    return app.exit(success);
  } catch (const CLI::ParseError& error) {
    std::cerr << "sightline: " << error.what() << " (see --help)\n";
    return 2;
  } catch (const sightline::core::InputError& error) {
    std::cerr << "sightline: " << error.what() << "\n";
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "sightline: internal error: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
