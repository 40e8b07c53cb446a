#pragma once

#include <span>
#include <string_view>

#include "core/task.hpp"

namespace mba {

// Told what the behavior layer decided, for logs and pictures. Every call
// comes from the thread running the cycle; the default does nothing.
class DecisionObserver {
 public:
  virtual ~DecisionObserver() = default;
  virtual void on_selection(TimePoint now, std::span<const TaskId> selected, std::span<const TaskId> deselected) {
    (void)now, (void)selected, (void)deselected;
  }
  // BPM.Activation: SNOW turned a behavior on for a task, or off.
  virtual void on_activation(TimePoint now, std::string_view behavior, TaskId task, bool active) {
    (void)now, (void)behavior, (void)task, (void)active;
  }
  // BPM.Exploitation: an active behavior's command started or stopped reaching the actuators.
  virtual void on_exploitation(TimePoint now, std::string_view behavior, bool exploited) {
    (void)now, (void)behavior, (void)exploited;
  }
};

}  // namespace mba
