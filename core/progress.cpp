#include "core/progress.h"

namespace sightline::core {

namespace {

std::atomic<ProgressReporter*> g_reporter{nullptr};

constexpr double kQuietSeconds = 1.0;  // work shorter than this shows nothing
constexpr double kInterval = 0.1;      // seconds between updates

}  // namespace

void set_progress_reporter(ProgressReporter* reporter) {
  g_reporter.store(reporter);
}

ProgressTask::ProgressTask(std::string name, double total)
    : name_(std::move(name)),
      total_(total > 0.0 ? total : 1.0),
      reporter_(g_reporter.load()),
      start_(std::chrono::steady_clock::now()),
      exceptions_(std::uncaught_exceptions()) {}

ProgressTask::~ProgressTask() {
  if (reporter_ && shown_.load()) {
    reporter_->finish(name_, seconds(),
                      std::uncaught_exceptions() > exceptions_ ? TaskEnd::stopped : TaskEnd::done);
  }
}

double ProgressTask::seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void ProgressTask::advance(double amount) {
  const double done = done_.fetch_add(amount) + amount;
  if (!reporter_ || done < next_look_.load(std::memory_order_relaxed)) return;
  next_look_.store(done + total_ / 256.0, std::memory_order_relaxed);
  report(done);
}

void ProgressTask::report(double done) {
  if (busy_.test_and_set(std::memory_order_acquire)) return;  // another thread reports
  const double t = seconds();
  if (t >= kQuietSeconds && t - last_shown_ >= kInterval) {
    last_shown_ = t;
    shown_.store(true);
    reporter_->update(name_, done < total_ ? done / total_ : 1.0, t);
  }
  busy_.clear(std::memory_order_release);
}

}  // namespace sightline::core
