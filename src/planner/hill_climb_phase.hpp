#pragma once

#include "planner/search_phase.hpp"

namespace mba::planner {

// `hill`: enforced hill climbing by the count of the relaxed plan's
// actions, over helpful actions only (FF, POPF), until a first plan
// (hill_climb_phase.cpp says how). Skipped once there is a plan, or once it
// has met a plateau it cannot leave. No parameter.
class HillClimbPhase final : public SearchPhase {
 public:
  bool run(SearchContext& search, bool last, std::stop_token stop, SearchOutcome& out) override;
  [[nodiscard]] bool races_to_a_first_plan() const override { return true; }
  PhaseEnd race(SearchContext& search, std::stop_token stop, SearchOutcome& out) override;

 private:
  PhaseEnd climb(SearchContext& search, std::stop_token stop, SearchOutcome& out);
  bool stuck_ = false;  // it ran dry (a plateau it could not leave): it would again
};

}  // namespace mba::planner
