// Threaded use of the workspace, as the real-time executor makes it. Run
// under ThreadSanitizer by .ci/run (ctest -L threaded).
#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <thread>

#include "../core/fixture.hpp"
#include "core/realtime_executor.hpp"
#include "core/selection.hpp"

namespace mba {
namespace {

TEST(ThreadedWorkspace, EveryListenerSeesEveryEventOnceInSequenceOrder) {
  testing::Workspace w;
  std::mutex seen_mutex;
  std::vector<std::uint64_t> seen;
  auto sub = w.dtw.subscribe({}, [&](const TaskEvent& e) {
    const std::lock_guard lock(seen_mutex);
    seen.push_back(e.sequence);
  });
  constexpr int kThreads = 4;
  constexpr int kTasksEach = 200;
  std::vector<std::jthread> threads;
  const std::array<SourceId, kThreads> sources{w.sources.obey, w.sources.explore, w.sources.select_task,
                                               w.sources.plan};
  for (int i = 0; i < kThreads; ++i) {
    threads.emplace_back([&, source = sources[static_cast<std::size_t>(i)]] {
      for (int k = 0; k < kTasksEach; ++k) {
        const TaskId id = w.dtw.add(source, {"Avoid", {}, {}});
        w.dtw.recommend(source, id, Recommendation::Recommend);
        (void)select_tasks(w.dtw);
        w.dtw.set_status(id, TaskStatus::Succeeded);
      }
    });
  }
  threads.clear();
  const std::lock_guard lock(seen_mutex);
  ASSERT_EQ(seen.size(), static_cast<std::size_t>(kThreads * kTasksEach * 3));
  for (std::size_t i = 0; i < seen.size(); ++i) ASSERT_EQ(seen[i], i + 1);
  EXPECT_EQ(w.dtw.query({.open_only = true}).size(), 0U);
}

TEST(ThreadedWorkspace, ModulesOnTheExecutorShareTheWorkspace) {
  testing::Workspace w;
  const WallClock clock;
  RealTimeExecutor executor{clock};
  std::atomic<int> submitted{0};
  std::atomic<int> selections{0};
  executor.add({"obey", std::chrono::milliseconds(1), [&](TimePoint) {
                  const TaskId id = w.dtw.add(w.sources.obey, {"Avoid", {}, {}});
                  w.dtw.recommend(w.sources.obey, id, Recommendation::Recommend);
                  ++submitted;
                }});
  executor.add({"select", std::chrono::milliseconds(1), [&](TimePoint) {
                  for (const Task& t : select_tasks(w.dtw)) w.dtw.remove(t.id);
                  ++selections;
                }});
  executor.start();
  while (submitted < 20 || selections < 20) clock.sleep_until(clock.now() + std::chrono::milliseconds(1));
  executor.stop();
  for (const Task& t : select_tasks(w.dtw)) w.dtw.remove(t.id);
  EXPECT_TRUE(w.dtw.query().empty());
}

}  // namespace
}  // namespace mba
