#pragma once

#include <map>
#include <optional>

#include "application/recipe.hpp"
#include "core/motivation.hpp"
#include "core/settings.hpp"
#include "motivations/world_model.hpp"

namespace mba {

// Rest (instinctual): keeps the robot where a task needs it to stay, as the
// stage of its recipe it is at says: through a period (a Guard's: it fails
// the task once its period has passed without the robot there), for some
// seconds (a Deliver-Message's stops to get and to give the message; a
// registration's, once its desk opens and before it closes), or,
// during a Recharge at the dock, until the battery is full. It moves the
// task on to its next stage, and completes it after the last. Stays for
// several tasks at one place run side by side.
//
// Settings: any constant of the application by its name (the paper's
// message_seconds, 5), full_battery (0.95), period (0.2 s).
class RestMotivation final : public Motivation {
 public:
  RestMotivation(const WorldModel& world, Settings& settings);
  SourceKind kind() const override { return SourceKind::Instinctual; }
  Duration period() const override { return period_; }
  void tick(MotivationContext& context) override;

 private:
  struct Stay {
    TaskId rest;
    TimePoint since;
  };

  [[nodiscard]] app::StayWindow stay_times(const Task& task) const;
  [[nodiscard]] Duration stay_seconds(const app::Stage& stage) const;
  // The last moment a stay can begin and still be over in time.
  [[nodiscard]] std::optional<TimePoint> latest_start(const Task& task) const;
  // Whether the stay for `task` is over; `since` is when it began.
  bool stay_done(MotivationContext& c, const Task& task, TimePoint since);
  [[nodiscard]] const app::Stage* stage_of(const Task& task) const;
  void complete(MotivationContext& c, const Task& task);
  void end_stay(MotivationContext& c, TaskId task, TaskStatus rest_status);

  const WorldModel& world_;
  std::map<std::string, double, std::less<>> constants_;
  double full_battery_;
  Duration period_;
  std::map<TaskId, Stay> stays_;  // by the task stayed for
};

}  // namespace mba
