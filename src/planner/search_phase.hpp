#pragma once

#include <stop_token>

#include "planner/search_context.hpp"

namespace mba::planner {

// One phase of the temporal search's schedule, as Fast Downward composes
// its iterated searches: each phase searches the shared state space with
// the shared evaluator and bounds, and leaves its plans in the outcome for
// the next phase to improve on. A kind of phase is one class and one entry
// in a PhaseRegistry (register_standard_phases shows how).
class SearchPhase {
 public:
  virtual ~SearchPhase() = default;
  SearchPhase() = default;
  SearchPhase(const SearchPhase&) = delete;
  SearchPhase& operator=(const SearchPhase&) = delete;

  // Its turn in the schedule; `last`: no phase comes after it. True when it
  // has searched the whole space (which proves the best plan optimal).
  virtual bool run(SearchContext& search, bool last, std::stop_token stop, SearchOutcome& out) = 0;

  // Whether it looks for a first plan only, and so takes turns with the
  // schedule's other leading such phases until one finds it (where several
  // agents act): one stuck on a plateau then keeps the time from another
  // for no longer than that one needs.
  [[nodiscard]] virtual bool races_to_a_first_plan() const { return false; }
  // One turn in that race, within the expansions the race gave it.
  virtual PhaseEnd race(SearchContext& /*search*/, std::stop_token /*stop*/, SearchOutcome& /*out*/) {
    return PhaseEnd::RanDry;
  }
};

}  // namespace mba::planner
