#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "pddl/writer.hpp"
#include "planner/builtin_planner.hpp"

namespace mba::reactive::testing {

// A planner the test controls: it records every problem it is asked, may
// refuse some (as if unsolvable), fail outright, or take its time; what it
// does answer, the built-in planner answers, so its plans are real.
class FakePlanner : public planner::Planner {
 public:
  std::string name() const override { return "fake"; }

  planner::PlanResult plan(const planner::PlanRequest& request, std::stop_token stop) override {
    ++calls;
    std::vector<std::string> objects;
    for (const auto& o : request.problem->objects) objects.push_back(o.name);
    asked.push_back(objects);
    if (delay.count() > 0) {
      const auto until = std::chrono::steady_clock::now() + delay;
      while (std::chrono::steady_clock::now() < until) {
        if (stop.stop_requested()) {
          ++stopped;
          return planner::PlanResult{.status = planner::PlanStatus::Cancelled, .message = "stopped"};
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
    }
    if (broken) return planner::PlanResult{.status = planner::PlanStatus::Failed, .message = "the fake is broken"};
    if (refuse && refuse(objects))
      return planner::PlanResult{.status = planner::PlanStatus::Unsolvable, .message = "refused"};
    return real.plan(request, stop);
  }

  std::atomic<int> calls = 0;
  std::atomic<int> stopped = 0;
  std::vector<std::vector<std::string>> asked;  // the objects of each problem (not for threaded tests)
  std::function<bool(const std::vector<std::string>&)> refuse;
  bool broken = false;
  std::chrono::milliseconds delay{0};
  planner::BuiltinPlanner real;
};

inline bool has(const std::vector<std::string>& objects, const std::string& name) {
  return std::find(objects.begin(), objects.end(), name) != objects.end();
}

}  // namespace mba::reactive::testing
