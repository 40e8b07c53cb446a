#pragma once

#include <condition_variable>
#include <memory>
#include <mutex>
#include <stop_token>
#include <thread>
#include <vector>

namespace mba::planner {

// Frees memory on a thread of its own. A search of millions of states takes
// seconds to free (the states' vectors and the duplicate table's keys, one
// free each: 8.7 s after a 60-s run on IPC 2002 zenotravel-time 2), and the
// plan it found is due at the deadline, not after the teardown.
class DeferredRelease {
 public:
  DeferredRelease();
  // Frees whatever is still queued before returning: nothing is leaked.
  ~DeferredRelease();
  DeferredRelease(const DeferredRelease&) = delete;
  DeferredRelease& operator=(const DeferredRelease&) = delete;

  // `spent` is destroyed on the releasing thread, soon.
  template <class T>
  void release(std::unique_ptr<T> spent) {
    if (spent) push(std::shared_ptr<void>(std::move(spent)));
  }

  // Returns once everything released so far is freed.
  void wait_until_empty();

 private:
  void push(std::shared_ptr<void> spent);
  void free_until_stopped(const std::stop_token& stop);

  std::mutex mutex_;
  std::condition_variable_any changed_;
  std::vector<std::shared_ptr<void>> queue_;
  bool freeing_ = false;
  std::jthread worker_;  // last: it starts once the members above exist
};

}  // namespace mba::planner
