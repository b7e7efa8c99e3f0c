#include "apps/help.h"

#include <CLI/CLI.hpp>

namespace sightline::apps {

const char* const kExitStatus =
    "Exit status: 0 on success; 2 on bad input (one line on stderr names the file, the place and "
    "what is wrong, and no output is written); 1 on an internal error.";

void set_examples(CLI::App* command, const std::vector<std::string>& examples) {
  std::string text = "\nExamples:\n";
  for (const auto& example : examples) text += "  " + example + "\n";
  command->footer(text + "\n" + kExitStatus);
}

}  // namespace sightline::apps
