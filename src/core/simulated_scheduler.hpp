#pragma once

#include <cstdint>
#include <functional>
#include <string_view>
#include <vector>

#include "core/clock.hpp"
#include "core/periodic_module.hpp"

namespace mba {

// Runs modules in simulated time: each tick happens at an exact multiple of
// its module's period (plus phase), earliest first, and ticks due at the same
// instant run in the order the modules were added. The result depends on
// nothing but the modules, so a run is the same on any machine and load.
class SimulatedScheduler {
 public:
  explicit SimulatedScheduler(ManualClock& clock) : clock_(clock) {}

  // Throws std::invalid_argument for a period that is not positive or a
  // negative phase.
  void add(PeriodicModule module);
  // Called after every tick (the trace recorder flushes its row there).
  void after_each_tick(std::function<void(TimePoint)> hook) { hooks_.push_back(std::move(hook)); }

  // Runs every tick due at or before `end`, then leaves the clock at `end`
  // (or at the tick that requested a stop).
  void run_until(TimePoint end);
  // From inside a tick: run_until returns once that tick is done.
  void request_stop() { stop_requested_ = true; }
  [[nodiscard]] bool stop_requested() const { return stop_requested_; }
  [[nodiscard]] std::uint64_t ticks_of(std::string_view module) const;

 private:
  struct Entry {
    PeriodicModule module;
    TimePoint next;
    std::uint64_t ticks = 0;
  };

  ManualClock& clock_;
  std::vector<Entry> entries_;
  std::vector<std::function<void(TimePoint)>> hooks_;
  bool stop_requested_ = false;
};

}  // namespace mba
