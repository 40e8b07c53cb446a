#include "core/clock.hpp"

#include <stdexcept>
#include <thread>

namespace mba {

void ManualClock::set(TimePoint t) {
  if (t < now()) throw std::invalid_argument("ManualClock::set: time cannot go backwards");
  now_us_.store(t.time_since_epoch().count(), std::memory_order_release);
}

TimePoint WallClock::now() const {
  return TimePoint{std::chrono::duration_cast<Duration>(std::chrono::steady_clock::now() - epoch_)};
}

void WallClock::sleep_until(TimePoint t) const { std::this_thread::sleep_until(epoch_ + t.time_since_epoch()); }

}  // namespace mba
