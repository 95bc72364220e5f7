// Long operations on a worker thread: progress seen from the main thread, the result taken there,
// and failures reported instead of thrown.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "editor/BackgroundTask.h"

namespace oe::editor {
namespace {

void waitFor(const BackgroundTask& t) {
  for (int i = 0; i < 2000 && !t.done(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
}

TEST(BackgroundTask, ReportsProgressAndFinishesOnTheCallingThread) {
  std::atomic<bool> go{false};
  int result = 0;
  std::thread::id finishedOn;
  BackgroundTask t("counting", [&](Progress& p) {
    p.begin("Counting", 4);
    p.advance(3);
    while (!go) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    p.advance();
    return BackgroundTask::Finish([&] {
      result = 42;
      finishedOn = std::this_thread::get_id();
    });
  });
  for (int i = 0; i < 2000 && t.progress().fraction() < 0.75f; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_FLOAT_EQ(t.progress().fraction(), 0.75f);
  EXPECT_EQ(t.progress().stage(), "Counting");
  EXPECT_FALSE(t.done());
  go = true;
  waitFor(t);
  ASSERT_TRUE(t.done());
  EXPECT_EQ(result, 0);  // nothing of the result is applied on the worker
  std::string error;
  t.finish([&](const std::string& e) { error = e; });
  EXPECT_EQ(result, 42);
  EXPECT_EQ(finishedOn, std::this_thread::get_id());
  EXPECT_TRUE(error.empty());
}

TEST(BackgroundTask, CancelReachesTheWorkOnlyWhenItIsCancellable) {
  // The work would run until cancelled (or for ever): it ends only because the cancel reached it.
  auto work = [](Progress& p) {
    int steps = 0;
    while (!p.cancelled() && steps < 100000000) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      ++steps;
    }
    bool stopped = p.cancelled();
    return BackgroundTask::Finish([stopped] { EXPECT_TRUE(stopped); });
  };
  BackgroundTask t("long", work, true);
  EXPECT_TRUE(t.cancellable());
  t.cancel();
  waitFor(t);
  ASSERT_TRUE(t.done());
  t.finish([](const std::string& e) { ADD_FAILURE() << e; });
  BackgroundTask save(
      "save", [](Progress& p) { return BackgroundTask::Finish([c = p.cancelled()] { EXPECT_FALSE(c); }); });
  save.cancel();  // not cancellable: ignored
  waitFor(save);
  save.finish([](const std::string& e) { ADD_FAILURE() << e; });
}

TEST(BackgroundTask, AnExceptionBecomesAnErrorMessage) {
  BackgroundTask t("Opening x",
                   [](Progress&) -> BackgroundTask::Finish { throw std::runtime_error("disk on fire"); });
  waitFor(t);
  std::string error;
  t.finish([&](const std::string& e) { error = e; });
  EXPECT_EQ(error, "Opening x failed: disk on fire");
}

}  // namespace
}  // namespace oe::editor
