#include "core/behavior.hpp"

namespace mba {

std::string_view to_string(BehaviorState state) {
  switch (state) {
    case BehaviorState::Running: return "running";
    case BehaviorState::Succeeded: return "succeeded";
    case BehaviorState::Failed: return "failed";
  }
  return "unknown";
}

}  // namespace mba
