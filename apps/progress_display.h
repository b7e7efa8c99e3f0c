#pragma once

#include <string>

#include "core/progress.h"

namespace sightline::apps {

// Progress on stderr: on a terminal one bar per task, redrawn in place
// ("sightline: visibility [########--------] 52% 3.1 s"); otherwise a plain
// line at each quarter of the work, so a log stays short. Installed by main
// unless --quiet is given.
class ProgressDisplay : public core::ProgressReporter {
 public:
  ProgressDisplay();
  void update(std::string_view task, double fraction, double seconds) override;
  void finish(std::string_view task, double seconds, core::TaskEnd end) override;

 private:
  bool terminal_;
  std::string task_;  // the task of the last line
  int quarter_ = 0;   // plain lines: the last quarter shown
};

}  // namespace sightline::apps
