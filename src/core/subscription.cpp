#include "core/subscription.hpp"

#include <algorithm>

namespace mba {

std::shared_ptr<SubscriberList::Subscriber> SubscriberList::add(TaskEventFilter filter, TaskEventListener listener) {
  auto subscriber = std::make_shared<Subscriber>();
  subscriber->filter = std::move(filter);
  subscriber->listener = std::move(listener);
  const std::lock_guard lock(mutex_);
  subscriber->id = next_id_++;
  subscribers_.push_back(subscriber);
  return subscriber;
}

void SubscriberList::remove(std::uint64_t id) {
  const std::lock_guard lock(mutex_);
  std::erase_if(subscribers_, [id](const auto& s) { return s->id == id; });
}

std::vector<std::shared_ptr<SubscriberList::Subscriber>> SubscriberList::snapshot() const {
  const std::lock_guard lock(mutex_);
  return subscribers_;
}

Subscription::Subscription(std::weak_ptr<SubscriberList> list, std::shared_ptr<SubscriberList::Subscriber> subscriber)
    : list_(std::move(list)), subscriber_(std::move(subscriber)) {}

Subscription& Subscription::operator=(Subscription&& other) noexcept {
  if (this != &other) {
    reset();
    list_ = std::move(other.list_);
    subscriber_ = std::move(other.subscriber_);
  }
  return *this;
}

void Subscription::reset() {
  if (!subscriber_) return;
  subscriber_->active = false;
  if (auto list = list_.lock()) list->remove(subscriber_->id);
  subscriber_.reset();
  list_.reset();
}

}  // namespace mba
