#include "reactive/planned_action.hpp"

#include <algorithm>

namespace mba::reactive {

std::vector<PlannedAction> to_actions(const pddl::Plan& plan, double origin, const std::vector<Goal>& goals) {
  std::vector<PlannedAction> out;
  for (const auto& s : plan.steps) {
    PlannedAction a;
    a.step = s;
    a.start = origin + s.time;
    a.duration = s.duration.value_or(0.0);
    const auto named = std::ranges::find_first_of(s.args, goals, {}, {}, &Goal::id);
    if (named != s.args.end()) a.goal = *named;
    out.push_back(std::move(a));
  }
  for (std::size_t i = out.size(); i-- > 0;)
    if (out[i].goal.empty() && i + 1 < out.size()) out[i].goal = out[i + 1].goal;
  return out;
}

}  // namespace mba::reactive
