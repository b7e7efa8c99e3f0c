#include "core/progress.h"

#include <chrono>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <tbb/parallel_for.h>

namespace sightline::core {
namespace {

// Records what a task reported.
struct Recorder : ProgressReporter {
  std::mutex mutex;
  std::vector<double> fractions;
  std::vector<std::string> finished;
  std::vector<TaskEnd> ends;
  void update(std::string_view task, double fraction, double seconds) override {
    std::lock_guard lock(mutex);
    EXPECT_EQ(task, "work");
    EXPECT_GE(seconds, 1.0);
    fractions.push_back(fraction);
  }
  void finish(std::string_view task, double, TaskEnd end) override {
    std::lock_guard lock(mutex);
    finished.emplace_back(task);
    ends.push_back(end);
  }
};

struct Installed {
  explicit Installed(ProgressReporter* r) { set_progress_reporter(r); }
  ~Installed() { set_progress_reporter(nullptr); }
};

TEST(Progress, WorkUnderASecondShowsNothing) {
  Recorder recorder;
  Installed installed(&recorder);
  {
    ProgressTask task("work", 1000);
    tbb::parallel_for(0, 1000, [&](int) { task.advance(); });
  }
  EXPECT_TRUE(recorder.fractions.empty());
  EXPECT_TRUE(recorder.finished.empty());
}

TEST(Progress, LongWorkReportsGrowingFractionsThenItsEnd) {
  Recorder recorder;
  Installed installed(&recorder);
  {
    ProgressTask task("work", 16);
    for (int i = 0; i < 16; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(110));
      task.advance();
    }
  }
  ASSERT_FALSE(recorder.fractions.empty());
  for (std::size_t i = 1; i < recorder.fractions.size(); ++i)
    EXPECT_GT(recorder.fractions[i], recorder.fractions[i - 1]);
  EXPECT_LE(recorder.fractions.back(), 1.0);
  EXPECT_GT(recorder.fractions.front(), 0.0);
  EXPECT_EQ(recorder.finished, std::vector<std::string>{"work"});
  EXPECT_EQ(recorder.ends, std::vector<TaskEnd>{TaskEnd::done});
}

TEST(Progress, ATaskLeftByAnExceptionEndsAsStopped) {
  Recorder recorder;
  Installed installed(&recorder);
  try {
    ProgressTask task("work", 4);
    for (int i = 0; i < 2; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(600));
      task.advance();
    }
    throw std::runtime_error("bad input");
  } catch (const std::runtime_error&) {
  }
  ASSERT_EQ(recorder.ends.size(), 1u);
  EXPECT_EQ(recorder.ends[0], TaskEnd::stopped);
  // A task that starts and ends while an exception is handled ends as done.
  try {
    throw std::runtime_error("outer");
  } catch (const std::runtime_error&) {
    ProgressTask task("work", 2);
    std::this_thread::sleep_for(std::chrono::milliseconds(1100));
    task.advance(2);
  }
  ASSERT_EQ(recorder.ends.size(), 2u);
  EXPECT_EQ(recorder.ends[1], TaskEnd::done);
}

TEST(Progress, ATaskKeepsTheReporterOfItsStart) {
  // Started without a reporter (a library user's default), a task reports to
  // none, even to one installed while it runs.
  ProgressTask task("work", 2);
  Recorder recorder;
  Installed installed(&recorder);
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  task.advance();
  task.advance();
  EXPECT_TRUE(recorder.fractions.empty());
}

}  // namespace
}  // namespace sightline::core
