#include "planner/achievers.hpp"

namespace mba::planner {

std::vector<std::vector<int>> achievers_by_atom(const pddl::GroundTask& task) {
  std::vector<std::vector<int>> achievers(task.atom_names.size());
  for (std::size_t i = 0; i < task.actions.size(); ++i)
    for (const auto* e : {&task.actions[i].start_effects, &task.actions[i].end_effects})
      e->for_each_add([&](int add) { achievers[static_cast<std::size_t>(add)].push_back(static_cast<int>(i)); });
  return achievers;
}

}  // namespace mba::planner
