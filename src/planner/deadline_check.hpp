#pragma once

#include <vector>

namespace mba::planner {

// One piece of work for an agent that does one thing at a time: it cannot
// start before `release` and must be done by `deadline`.
struct DeadlineJob {
  double release = 0.0;
  double duration = 0.0;
  double deadline = 0.0;
};

// Whether one machine, free from `available`, can do every job in time even
// if it may interrupt and resume them (Horn's earliest-deadline-first rule,
// which is optimal for that relaxation). When it cannot, no real schedule
// can either: a search state with such jobs ahead is a dead end, however
// good the relaxed planning graph finds it.
bool deadlines_can_be_met(std::vector<DeadlineJob> jobs, double available);

}  // namespace mba::planner
