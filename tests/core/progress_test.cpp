#include "core/progress.h"

#include <chrono>
#include <mutex>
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
  void update(std::string_view task, double fraction, double seconds) override {
    std::lock_guard lock(mutex);
    EXPECT_EQ(task, "work");
    EXPECT_GE(seconds, 1.0);
    fractions.push_back(fraction);
  }
  void finish(std::string_view task, double) override {
    std::lock_guard lock(mutex);
    finished.emplace_back(task);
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
