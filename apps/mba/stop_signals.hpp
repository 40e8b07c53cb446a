#pragma once

#include <stop_token>
#include <thread>

namespace mba::cli {

// SIGINT and SIGTERM as a stop request, for the commands that run until
// told to stop (a simulator, a decision layer, a planner on the network).
// While one lives, the two signals are blocked and a thread of its own
// waits for them; it must be made before any other thread (DDS starts
// several), so that they inherit the mask and none dies of the signal.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();  // the waiter stops within 0.1 s
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  [[nodiscard]] std::stop_token token() const { return source_.get_token(); }

 private:
  std::stop_source source_;
  std::jthread waiter_;
};

}  // namespace mba::cli
