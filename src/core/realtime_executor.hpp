#pragma once

#include <condition_variable>
#include <exception>
#include <mutex>
#include <stop_token>
#include <thread>
#include <vector>

#include "core/clock.hpp"
#include "core/periodic_module.hpp"

namespace mba {

// Runs each module on a thread of its own at its period, in wall-clock time:
// the way the architecture runs on a real robot, its modules concurrent as
// in the paper. A tick that overruns its period delays the next one rather
// than queueing catch-up ticks.
class RealTimeExecutor {
 public:
  explicit RealTimeExecutor(const Clock& clock) : clock_(clock) {}
  RealTimeExecutor(const RealTimeExecutor&) = delete;
  RealTimeExecutor& operator=(const RealTimeExecutor&) = delete;
  ~RealTimeExecutor();

  // Before start(); throws std::invalid_argument like SimulatedScheduler::add.
  void add(PeriodicModule module);
  void start();
  // Stops every thread and waits for them. Rethrows the first exception a
  // tick threw (a failing module stops them all).
  void stop();
  [[nodiscard]] bool running() const { return !threads_.empty(); }

 private:
  void run(std::stop_token stop, const PeriodicModule& module);
  void fail(std::exception_ptr error);

  const Clock& clock_;
  std::vector<PeriodicModule> modules_;
  std::stop_source stop_source_;
  std::vector<std::jthread> threads_;
  std::mutex mutex_;
  std::condition_variable_any wake_;
  std::exception_ptr error_;
};

}  // namespace mba
