#include "apps/progress_display.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace sightline::apps {

ProgressDisplay::ProgressDisplay() : terminal_(isatty(STDERR_FILENO) == 1) {}

void ProgressDisplay::update(std::string_view task, double fraction, double seconds) {
  if (task != task_) task_ = task, quarter_ = 0;
  const int percent = static_cast<int>(std::floor(100.0 * fraction));
  if (terminal_) {
    constexpr int kWidth = 24;
    const int filled = static_cast<int>(kWidth * fraction);
    std::fprintf(stderr, "\r\033[Ksightline: %.*s [%s%s] %3d%% %.1f s",
                 static_cast<int>(task.size()), task.data(), std::string(filled, '#').c_str(),
                 std::string(kWidth - filled, '-').c_str(), percent, seconds);
  } else {
    const int quarter = static_cast<int>(4.0 * fraction);
    if (quarter <= quarter_) return;
    quarter_ = quarter;
    std::fprintf(stderr, "sightline: %.*s %d%% (%.1f s)\n", static_cast<int>(task.size()),
                 task.data(), percent, seconds);
  }
  std::fflush(stderr);
}

void ProgressDisplay::finish(std::string_view task, double seconds, core::TaskEnd end) {
  std::fprintf(stderr, "%ssightline: %.*s %s %.1f s\n", terminal_ ? "\r\033[K" : "",
               static_cast<int>(task.size()), task.data(),
               end == core::TaskEnd::done ? "done in" : "stopped after", seconds);
  task_.clear();
  quarter_ = 0;
}

}  // namespace sightline::apps
