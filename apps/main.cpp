// sightline: the command-line program. Registers the subcommands, turns bad
// input (core::InputError, a bad command line) into one line on stderr and
// exit status 2, and any other failure into exit status 1.
#include <algorithm>
#include <iostream>
#include <string_view>

#include <CLI/CLI.hpp>

#include "apps/commands.h"
#include "apps/help.h"
#include "apps/progress_display.h"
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
  // Progress of work over a second on stderr, unless --quiet (read before
  // parsing: subcommands run while the command line is parsed).
  bool quiet_flag = false;  // acted on before parsing, below
  app.add_flag("-q,--quiet", quiet_flag, "No progress on stderr (anywhere on the command line)");
  app.fallthrough();
  sightline::apps::ProgressDisplay progress;
  const bool quiet = std::any_of(argv + 1, argv + argc, [](const char* a) {
    return std::string_view(a) == "--quiet" || std::string_view(a) == "-q";
  });
  if (!quiet) sightline::core::set_progress_reporter(&progress);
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
