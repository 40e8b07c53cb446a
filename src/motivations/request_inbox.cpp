#include "motivations/request_inbox.hpp"

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <utility>

namespace mba {

namespace {

// Moves up to `max` items off the front of `queue`.
template <class T>
std::vector<T> take_front(std::deque<T>& queue, std::size_t max) {
  const auto n = static_cast<std::ptrdiff_t>(std::min(max, queue.size()));
  std::vector<T> out(std::make_move_iterator(queue.begin()), std::make_move_iterator(queue.begin() + n));
  queue.erase(queue.begin(), queue.begin() + n);
  return out;
}

}  // namespace

RequestInbox::RequestInbox(std::size_t capacity, std::size_t answer_capacity)
    : capacity_(capacity), answer_capacity_(answer_capacity) {}

bool RequestInbox::push(IncomingRequest request) {
  const std::scoped_lock lock{mutex_};
  if (requests_.size() >= capacity_) {
    ++dropped_;
    return false;
  }
  requests_.push_back(std::move(request));
  return true;
}

std::vector<IncomingRequest> RequestInbox::take(std::size_t max) {
  const std::scoped_lock lock{mutex_};
  return take_front(requests_, max);
}

bool RequestInbox::answer(RequestAnswer answer) {
  const std::scoped_lock lock{mutex_};
  if (answers_.size() >= answer_capacity_) {
    ++answers_dropped_;
    return false;
  }
  answers_.push_back(std::move(answer));
  return true;
}

std::vector<RequestAnswer> RequestInbox::take_answers(std::size_t max) {
  const std::scoped_lock lock{mutex_};
  return take_front(answers_, max);
}

void RequestInbox::switch_planner(bool on) {
  const std::scoped_lock lock{mutex_};
  planner_switch_ = on;
}

std::optional<bool> RequestInbox::take_planner_switch() {
  const std::scoped_lock lock{mutex_};
  return std::exchange(planner_switch_, std::nullopt);
}

std::size_t RequestInbox::size() const {
  const std::scoped_lock lock{mutex_};
  return requests_.size();
}

std::uint64_t RequestInbox::dropped() const {
  const std::scoped_lock lock{mutex_};
  return dropped_;
}

std::uint64_t RequestInbox::answers_dropped() const {
  const std::scoped_lock lock{mutex_};
  return answers_dropped_;
}

}  // namespace mba
