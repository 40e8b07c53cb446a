#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

#include "core/task_event.hpp"

namespace mba {

using TaskEventListener = std::function<void(const TaskEvent&)>;

// The listeners of one workspace. Shared with the Subscription handles, so
// that a handle outliving its workspace is harmless.
class SubscriberList {
 public:
  struct Subscriber {
    std::uint64_t id = 0;
    TaskEventFilter filter;
    TaskEventListener listener;
    std::atomic<bool> active{true};
  };

  std::shared_ptr<Subscriber> add(TaskEventFilter filter, TaskEventListener listener);
  void remove(std::uint64_t id);
  // A copy, so that listeners may subscribe or unsubscribe while being called.
  [[nodiscard]] std::vector<std::shared_ptr<Subscriber>> snapshot() const;

 private:
  mutable std::mutex mutex_;
  std::uint64_t next_id_ = 1;
  std::vector<std::shared_ptr<Subscriber>> subscribers_;
};

// Keeps a listener subscribed for as long as it lives (RAII). Unsubscribing
// stops deliveries that have not started; it does not wait for one that a
// listener is running on another thread.
class Subscription {
 public:
  Subscription() = default;
  Subscription(std::weak_ptr<SubscriberList> list, std::shared_ptr<SubscriberList::Subscriber> subscriber);
  Subscription(Subscription&&) noexcept = default;
  Subscription& operator=(Subscription&& other) noexcept;
  Subscription(const Subscription&) = delete;
  Subscription& operator=(const Subscription&) = delete;
  ~Subscription() { reset(); }

  void reset();
  [[nodiscard]] bool active() const { return subscriber_ && subscriber_->active; }

 private:
  std::weak_ptr<SubscriberList> list_;
  std::shared_ptr<SubscriberList::Subscriber> subscriber_;
};

}  // namespace mba
