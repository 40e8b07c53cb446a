#pragma once

#include <mutex>

#include "core/percepts.hpp"

namespace mba {

// The latest percepts, shared between the module that senses (a simulator,
// a robot driver) and the modules that read them, possibly on other threads.
class PerceptBuffer {
 public:
  void publish(Percepts percepts) {
    const std::lock_guard lock(mutex_);
    latest_ = std::move(percepts);
  }
  [[nodiscard]] Percepts latest() const {
    const std::lock_guard lock(mutex_);
    return latest_;
  }

 private:
  mutable std::mutex mutex_;
  Percepts latest_;
};

}  // namespace mba
