#pragma once

#include <functional>
#include <string>

#include "geometry/mission_time.hpp"

namespace mba {

// Anything that runs at its own rate: a motivation, the behavior layer, the
// simulator, a sensor driver. Both schedulers run the same modules.
struct PeriodicModule {
  std::string name;
  Duration period{};
  std::function<void(TimePoint now)> tick;
  Duration phase{};  // first tick at mission start + phase
};

}  // namespace mba
