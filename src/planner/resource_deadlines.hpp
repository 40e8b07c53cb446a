#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "pddl/ground_task.hpp"
#include "planner/deadline_check.hpp"
#include "planner/temporal_relaxation.hpp"

namespace mba::planner {

// Goals that only actions holding a unit resource achieve (an image sent
// only through an antenna), where those resources can work only in windows
// that close (while a satellite is in view). The relaxed planning graph
// fits each such action into its window alone; whether all of them fit on
// the resources they share, it cannot see, and a search that starts the
// work too late finds out only deep below. This sees it at once: the goals
// still to do against the time their resources are still open (see
// work_fits_in_windows), from the relaxation's earliest starts and latest
// ends. Where no window closes, it never says no, and costs nothing.
class ResourceDeadlines {
 public:
  explicit ResourceDeadlines(const pddl::GroundTask& task);

  // Whether there is anything to check: goals done only by resources some
  // window constrains.
  [[nodiscard]] bool active() const { return !jobs_.empty(); }
  // After relaxation.estimate(state, now, pending, ...): false when the goals
  // left cannot all be done in time, in any schedule.
  [[nodiscard]] bool can_be_met(const pddl::State& state, double now, std::span<const ScheduledEnd> pending,
                                const TemporalRelaxation& relaxation) const;

 private:
  struct Job {
    int atom = -1;
    std::vector<int> achievers;
    std::uint64_t resources = 0;
    double duration = 0.0;  // the shortest of its achievers'
  };
  struct Resource {
    std::vector<int> window_atoms;  // the windows its actions need throughout, each once
    bool always_open = false;       // some action of it needs none
  };

  std::vector<Resource> resources_;   // at most 64, one bit each
  std::vector<std::uint64_t> holds_;  // per action, the resources it holds
  std::vector<Job> jobs_;
  // Scratch for can_be_met, reused: the search calls it for every state.
  mutable std::vector<std::vector<OpenInterval>> open_;
  mutable std::vector<ResourceJob> due_;
};

}  // namespace mba::planner
