#include "core/simulated_scheduler.hpp"

#include <fmt/format.h>
#include <stdexcept>

namespace mba {

void SimulatedScheduler::add(PeriodicModule module) {
  if (module.period <= Duration::zero()) {
    throw std::invalid_argument(fmt::format("module '{}': period must be positive", module.name));
  }
  if (module.phase < Duration::zero()) {
    throw std::invalid_argument(fmt::format("module '{}': phase must not be negative", module.name));
  }
  if (!module.tick) throw std::invalid_argument(fmt::format("module '{}' has no tick", module.name));
  const TimePoint first = mission_start() + module.phase;
  entries_.push_back({std::move(module), std::max(first, clock_.now()), 0});
}

void SimulatedScheduler::run_until(TimePoint end) {
  while (!stop_requested_) {
    Entry* due = nullptr;
    for (Entry& e : entries_) {
      if (due == nullptr || e.next < due->next) due = &e;
    }
    if (due == nullptr || due->next > end) break;
    const TimePoint now = due->next;
    clock_.set(now);
    due->next += due->module.period;  // before the tick, which may add modules
    ++due->ticks;
    auto tick = due->module.tick;  // `due` may dangle if the tick adds a module
    tick(now);
    for (auto& hook : hooks_) hook(now);
  }
  if (!stop_requested_ && clock_.now() < end) clock_.set(end);
}

std::uint64_t SimulatedScheduler::ticks_of(std::string_view module) const {
  for (const auto& e : entries_) {
    if (e.module.name == module) return e.ticks;
  }
  return 0;
}

}  // namespace mba
