#pragma once

#include <atomic>
#include <chrono>
#include <string>
#include <string_view>

namespace sightline::core {

// How a task ended: its work done, or stopped by an exception (bad input
// found, a work limit reached) before that.
enum class TaskEnd { done, stopped };

// How a program shows the progress of long work (a bar on a terminal, plain
// lines in a log). The libraries only report, through ProgressTask; nothing is
// shown unless a program installs a reporter. Calls may come from any thread,
// one at a time (ProgressTask serializes them).
class ProgressReporter {
 public:
  virtual ~ProgressReporter() = default;
  // The task has done `fraction` (0..1) of its work after `seconds`; called
  // only once a task has run for a second, at most ten times a second.
  virtual void update(std::string_view task, double fraction, double seconds) = 0;
  // The task has ended after `seconds` (called only if update was).
  virtual void finish(std::string_view task, double seconds, TaskEnd end) = 0;
};

// Installs the reporter for every task that starts from now on (nullptr: none,
// the default). The reporter must outlive those tasks.
void set_progress_reporter(ProgressReporter* reporter);

// One piece of long work with a known amount of it ("visibility", the number
// of edge chunks): advance() as parts are done, from any thread. Reporting
// costs an atomic add per advance and a look at the clock every 1/256 of the
// work; without a reporter, only the add. A task that ends while an exception
// unwinds past it ends as stopped.
class ProgressTask {
 public:
  ProgressTask(std::string name, double total);
  ~ProgressTask();
  ProgressTask(const ProgressTask&) = delete;
  ProgressTask& operator=(const ProgressTask&) = delete;

  void advance(double amount = 1.0);

 private:
  double seconds() const;
  void report(double done);

  std::string name_;
  double total_;
  ProgressReporter* reporter_;
  std::chrono::steady_clock::time_point start_;
  std::atomic<double> done_{0.0};
  std::atomic<double> next_look_{0.0};
  std::atomic<bool> shown_{false};
  std::atomic_flag busy_ = ATOMIC_FLAG_INIT;
  int exceptions_;            // in flight when the task started
  double last_shown_ = -1.0;  // seconds, guarded by busy_
};

}  // namespace sightline::core
