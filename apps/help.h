#pragma once

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace sightline::apps {

// The exit statuses, as every --help and the README state them.
extern const char* const kExitStatus;

// Ends a command's --help with examples that work when pasted, in order (a
// later one may read what an earlier one wrote, and `out/` is what `sightline
// demo` writes), then the exit statuses. A test runs every example.
void set_examples(CLI::App* command, const std::vector<std::string>& examples);

}  // namespace sightline::apps
