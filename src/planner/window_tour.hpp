#pragma once

#include <functional>
#include <span>

#include "planner/location_graph.hpp"

namespace mba::planner {

// An action the agent must still do at one place, inside time windows.
struct TourJob {
  int place = -1;
  double duration = 0.0;
  int action = -1;
};

// The earliest time by which the agent, free at `place` from `start`, can
// have done every job in some order, travelling the shortest ways between
// them and starting each where `fit(action, arrival, duration)` says its
// windows allow (infinity: none). A dynamic programme over the subsets of
// jobs, exact for these jobs alone: every other task only adds time, so
// it is a lower bound on the time all of them are done, and infinity proves
// a dead end that a relaxation running everything in parallel cannot see.
// Exponential in the jobs: give it a handful (the most urgent ones).
using WindowFit = std::function<double(int action, double arrival, double duration)>;
double earliest_tour_end(const LocationGraph& graph, int place, double start, std::span<const TourJob> jobs,
                         const WindowFit& fit);

}  // namespace mba::planner
