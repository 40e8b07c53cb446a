#include "scenario/architecture_spec.hpp"

#include "behaviors/standard_behaviors.hpp"
#include "motivations/framework_tasks.hpp"

namespace mba {

ArchitectureSpec paper_architecture() {
  ArchitectureSpec a;
  a.motivations = {"Survive", "Obey", "Explore", "Rest", "Select Task", "Navigate", "Plan"};
  a.behaviors = {"Localize", "Avoid", "Rest", "Goto", "Move", "Wander"};
  a.order = behaviors::default_subsumption_order();
  for (std::string_view type : {tasks::kAvoid, tasks::kRest, tasks::kGoto, tasks::kWander, tasks::kLocalize})
    a.snow.emplace_back(std::string{type}, std::string{type});
  return a;
}

}  // namespace mba
