#include "sim/door.hpp"

#include <algorithm>

namespace mba::sim {

bool Door::closed_at(TimePoint t) const {
  bool closed = initially_closed;
  for (TimePoint toggle : toggles) {
    if (toggle > t) break;
    closed = !closed;
  }
  return closed;
}

}  // namespace mba::sim
