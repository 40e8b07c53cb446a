#pragma once

#include <atomic>
#include <chrono>

#include "geometry/mission_time.hpp"

namespace mba {

// Where every module gets the time from. Nothing in MBA reads the wall clock
// except WallClock, so that one program runs in simulated time
// (deterministic, faster than real time) and in real time alike.
class Clock {
 public:
  virtual ~Clock() = default;
  [[nodiscard]] virtual TimePoint now() const = 0;
  // Blocks until now() >= t. A simulated clock never blocks: time moves
  // only when its scheduler moves it.
  virtual void sleep_until(TimePoint t) const = 0;
};

// Simulated time, moved forward by a scheduler. Reading is thread-safe.
class ManualClock final : public Clock {
 public:
  [[nodiscard]] TimePoint now() const override { return TimePoint{Duration{now_us_.load(std::memory_order_acquire)}}; }
  void sleep_until(TimePoint) const override {}
  // Moves time to `t`; throws std::invalid_argument if `t` is in the past.
  void set(TimePoint t);
  void advance(Duration d) { set(now() + d); }

 private:
  std::atomic<Duration::rep> now_us_{0};
};

// Real time since the clock was made, from the steady clock.
class WallClock final : public Clock {
 public:
  WallClock() : epoch_(std::chrono::steady_clock::now()) {}
  [[nodiscard]] TimePoint now() const override;
  void sleep_until(TimePoint t) const override;

 private:
  std::chrono::steady_clock::time_point epoch_;
};

}  // namespace mba
