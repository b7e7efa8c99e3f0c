#pragma once

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace sightline::apps {

// The sightline program's command line: the description, --version, --quiet
// and every subcommand, registered on `app`.
void register_program(CLI::App& app);

// Runs one command line of the program in this process, exactly as
// `sightline ARGUMENTS...` would (the demo makes its pictures so). Throws what
// the command throws: core::InputError for bad input, CLI::ParseError for a
// bad command line.
void run_command(const std::vector<std::string>& arguments);

}  // namespace sightline::apps
