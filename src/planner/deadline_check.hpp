#pragma once

#include <cstdint>
#include <span>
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

// When a resource can work: from `open` to `close` (infinity: for good).
struct OpenInterval {
  double open = 0.0;
  double close = 0.0;
};

// A piece of work that any of some resources (bit r: resource r) may do,
// between `release` and `deadline`.
struct ResourceJob {
  double release = 0.0;
  double duration = 0.0;
  double deadline = 0.0;
  std::uint64_t resources = 0;
};

// Whether the resources, each open only in its intervals (sorted, disjoint),
// can possibly do every job in time: for every interval from a release to a
// deadline, the work that must fall inside it is no more than the time the
// resources that may do it are open inside it. Work may be split between
// resources and interrupted (where one resource does everything, this is
// exactly the rule above); when even that fails, no real schedule exists.
bool work_fits_in_windows(std::vector<ResourceJob> jobs, std::span<const std::vector<OpenInterval>> open);

}  // namespace mba::planner
