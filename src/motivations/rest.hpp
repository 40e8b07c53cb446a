#pragma once

#include <map>

#include "core/motivation.hpp"
#include "motivations/world_model.hpp"

namespace mba {

// Rest (instinctual): keeps the robot where a task needs it to stay. At a
// Guard's area it rests until the guard period is over (and fails the Guard
// once its period has passed without it); at a Deliver-Message's `from` and
// `to` it stops briefly to get and to give the message; at the dock, during
// a Recharge, until the battery is full. It completes those tasks. Stays for
// several tasks at one place run side by side.
//
// Settings: message_seconds (5), full_battery (0.95), period (0.2 s).
class RestMotivation final : public Motivation {
 public:
  RestMotivation(const WorldModel& world, const PluginConfig& config);
  SourceKind kind() const override { return SourceKind::Instinctual; }
  Duration period() const override { return period_; }
  void tick(MotivationContext& context) override;

 private:
  struct Stay {
    TaskId rest;
    TimePoint since;
  };

  // Whether the stay for `task` is over; `since` is when it began.
  bool stay_done(MotivationContext& c, const Task& task, TimePoint since);
  void complete(MotivationContext& c, const Task& task);
  void end_stay(MotivationContext& c, TaskId task, TaskStatus rest_status);

  const WorldModel& world_;
  Duration message_time_;
  double full_battery_;
  Duration period_;
  std::map<TaskId, Stay> stays_;  // by the task stayed for
};

}  // namespace mba
