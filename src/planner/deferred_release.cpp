#include "planner/deferred_release.hpp"

namespace mba::planner {

DeferredRelease::DeferredRelease() : worker_([this](const std::stop_token& stop) { free_until_stopped(stop); }) {}

DeferredRelease::~DeferredRelease() {
  worker_.request_stop();
  worker_.join();
}

void DeferredRelease::push(std::shared_ptr<void> spent) {
  {
    const std::scoped_lock lock{mutex_};
    queue_.push_back(std::move(spent));
  }
  changed_.notify_all();
}

void DeferredRelease::wait_until_empty() {
  std::unique_lock lock{mutex_};
  changed_.wait(lock, [this] { return queue_.empty() && !freeing_; });
}

void DeferredRelease::free_until_stopped(const std::stop_token& stop) {
  std::unique_lock lock{mutex_};
  while (true) {
    changed_.wait(lock, stop, [this] { return !queue_.empty(); });
    if (queue_.empty()) return;  // stopped with nothing left to free
    std::vector<std::shared_ptr<void>> batch;
    batch.swap(queue_);
    freeing_ = true;
    lock.unlock();
    batch.clear();  // the frees, outside the lock
    lock.lock();
    freeing_ = false;
    changed_.notify_all();
  }
}

}  // namespace mba::planner
