// sightline: the command-line program. Turns bad input (core::InputError, a
// bad command line) into one line on stderr and exit status 2, and any other
// failure into exit status 1; shows progress unless --quiet.
#include <algorithm>
#include <iostream>
#include <string_view>

#include <CLI/CLI.hpp>

#include "apps/program.h"
#include "apps/progress_display.h"
#include "core/input_error.h"

int main(int argc, char** argv) {
  CLI::App app;
  sightline::apps::register_program(app);
  sightline::apps::ProgressDisplay progress;
  const bool quiet = std::any_of(argv + 1, argv + argc, [](const char* a) {
    return std::string_view(a) == "--quiet" || std::string_view(a) == "-q";
  });
  if (!quiet) sightline::core::set_progress_reporter(&progress);
  int status = 0;
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& success) {  // --help, --version
    status = app.exit(success);
  } catch (const CLI::ParseError& error) {
    std::cerr << "sightline: " << error.what() << " (see --help)\n";
    status = 2;
  } catch (const sightline::core::InputError& error) {
    std::cerr << "sightline: " << error.what() << "\n";
    status = 2;
  } catch (const std::exception& error) {
    std::cerr << "sightline: internal error: " << error.what() << "\n";
    status = 1;
  }
  sightline::core::set_progress_reporter(nullptr);
  return status;
}
