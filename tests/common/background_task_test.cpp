// BackgroundTask: the same result on a second thread or on the caller's, errors at get().
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <thread>

#include "core/common/background_task.h"

namespace ms {
namespace {

TEST(BackgroundTask, GivesTheSameResultConcurrentlyAndInline) {
  const auto work = [] {
    std::string text;
    for (int i = 0; i < 1000; ++i) text += std::to_string(i % 7);
    return text;
  };
  BackgroundTask<std::string> concurrent(true, work), inlineTask(false, work);
  EXPECT_EQ(concurrent.get(), inlineTask.get());
  EXPECT_EQ(concurrent.get().size(), 1000u);  // a second get() returns the same object
}

TEST(BackgroundTask, RunsConcurrentWorkOnAnotherThreadAndInlineWorkOnTheCaller) {
  const std::thread::id caller = std::this_thread::get_id();
  BackgroundTask<std::thread::id> concurrent(true, [] { return std::this_thread::get_id(); });
  BackgroundTask<std::thread::id> inlineTask(false, [] { return std::this_thread::get_id(); });
  EXPECT_NE(concurrent.get(), caller);
  EXPECT_EQ(inlineTask.get(), caller);
}

TEST(BackgroundTask, InlineWorkWaitsForTheFirstGet) {
  std::atomic<int> runs{0};
  BackgroundTask<int> task(false, [&] { return ++runs; });
  EXPECT_EQ(runs.load(), 0);
  EXPECT_EQ(task.get(), 1);
  EXPECT_EQ(task.get(), 1);
  EXPECT_EQ(runs.load(), 1);
}

TEST(BackgroundTask, RethrowsTheWorksErrorAtEveryGet) {
  for (const bool concurrent : {true, false}) {
    BackgroundTask<int> task(concurrent, []() -> int { throw std::runtime_error("ordering failed"); });
    EXPECT_THROW(task.get(), std::runtime_error);
    EXPECT_THROW(task.get(), std::runtime_error);
  }
}

TEST(BackgroundTask, DestructorWaitsForWorkThatWasNeverCollected) {
  std::atomic<bool> finished{false};
  {
    BackgroundTask<int> task(true, [&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      finished = true;
      return 0;
    });
  }
  EXPECT_TRUE(finished.load());
}

}  // namespace
}  // namespace ms
