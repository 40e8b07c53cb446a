#pragma once

#include <cstdint>
#include <stdexcept>
#include <vector>

namespace mba::nav {

// A monotone priority queue over integer priorities (Dial's buckets): every
// pushed priority lies within `span` of the smallest one not yet popped, as
// in Dijkstra and A* with a consistent heuristic and bounded step costs.
// Push and pop are constant time, where a binary heap's logarithm, paid in
// cache misses, dominates a grid search. Within one priority the newest
// entry comes out first, which on a grid favours the deeper path.
template <class Value>
class BucketQueue {
 public:
  explicit BucketQueue(std::int64_t span) : buckets_(static_cast<std::size_t>(span) + 1) {}

  void push(std::int64_t priority, const Value& value) {
    if (!started_) {
      current_ = priority;
      started_ = true;
    }
    if (priority < current_ || priority - current_ >= static_cast<std::int64_t>(buckets_.size())) {
      throw std::logic_error("BucketQueue: priority outside the monotone window");
    }
    buckets_[slot(priority)].push_back(value);
    ++size_;
  }

  [[nodiscard]] bool empty() const { return size_ == 0; }

  // The smallest priority's newest value, and that priority.
  std::pair<std::int64_t, Value> pop() {
    while (buckets_[slot(current_)].empty()) ++current_;
    auto& bucket = buckets_[slot(current_)];
    Value v = bucket.back();
    bucket.pop_back();
    --size_;
    return {current_, v};
  }

 private:
  [[nodiscard]] std::size_t slot(std::int64_t priority) const {
    return static_cast<std::size_t>(priority % static_cast<std::int64_t>(buckets_.size()));
  }
  std::vector<std::vector<Value>> buckets_;
  std::int64_t current_ = 0;  // no priority below this is left
  std::size_t size_ = 0;
  bool started_ = false;
};

}  // namespace mba::nav
