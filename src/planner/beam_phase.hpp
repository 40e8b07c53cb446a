#pragma once

#include <cstddef>

#include "planner/search_phase.hpp"

namespace mba::planner {

// `beam:WIDTH`: breadth-first by happenings, keeping at each depth only the
// WIDTH states with the best admissible bound (beam_phase.cpp says why).
// Incomplete, with bounded work; it has searched the whole space when it
// never left a state out. Where a beam before it in the schedule shows that
// this one would not fit in what is left, it runs narrower, or not at all.
class BeamPhase final : public SearchPhase {
 public:
  explicit BeamPhase(std::size_t width) : width_(width) {}
  bool run(SearchContext& search, bool last, std::stop_token stop, SearchOutcome& out) override;

 private:
  std::size_t width_;
};

}  // namespace mba::planner
