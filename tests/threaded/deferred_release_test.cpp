// The built-in planner frees a search's states on a thread of its own, so
// that a plan found by the deadline is returned by it. Runs under
// ThreadSanitizer in CI.
#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <thread>

#include "planner/deferred_release.hpp"

namespace mba::planner {
namespace {

// Records which thread destroyed it.
struct Witness {
  std::mutex* mutex;
  std::thread::id* freed_by;
  Witness(std::mutex* m, std::thread::id* id) : mutex(m), freed_by(id) {}
  Witness(const Witness&) = delete;
  Witness& operator=(const Witness&) = delete;
  ~Witness() {
    const std::scoped_lock lock{*mutex};
    *freed_by = std::this_thread::get_id();
  }
};

struct Counted {
  std::atomic<int>* freed;
  explicit Counted(std::atomic<int>* f) : freed(f) {}
  Counted(const Counted&) = delete;
  Counted& operator=(const Counted&) = delete;
  ~Counted() { ++*freed; }
};

TEST(DeferredRelease, FreesOnAThreadOtherThanTheCallers) {
  std::mutex mutex;
  std::thread::id freed_by;
  DeferredRelease release;
  release.release(std::make_unique<Witness>(&mutex, &freed_by));
  release.wait_until_empty();
  const std::scoped_lock lock{mutex};
  EXPECT_NE(freed_by, std::thread::id{});
  EXPECT_NE(freed_by, std::this_thread::get_id());
}

TEST(DeferredRelease, FreesEverythingStillQueuedWhenItIsDestroyed) {
  std::atomic<int> freed{0};
  {
    DeferredRelease release;
    for (int i = 0; i < 1000; ++i) release.release(std::make_unique<Counted>(&freed));
  }
  EXPECT_EQ(freed.load(), 1000);
}

TEST(DeferredRelease, TakesNothingFromAnEmptyPointer) {
  DeferredRelease release;
  release.release(std::unique_ptr<int>{});
  release.wait_until_empty();
  std::atomic<int> freed{0};
  release.release(std::make_unique<Counted>(&freed));
  release.wait_until_empty();
  EXPECT_EQ(freed.load(), 1);
}

}  // namespace
}  // namespace mba::planner
