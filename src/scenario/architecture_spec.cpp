#include "scenario/architecture_spec.hpp"

#include "behaviors/standard_behaviors.hpp"
#include "motivations/framework_tasks.hpp"

#include <algorithm>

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

void lay_over(ArchitectureSpec& spec, const app::ArchitectureSection& section, ArchitecturePlaces& places) {
  const auto take = [&](const auto& given, auto& list, const char* key) {
    if (!given) return false;
    list = given->value;
    places[std::string{"architecture."} + key] = given->at;
    return true;
  };
  take(section.motivations, spec.motivations, "motivations");
  if (take(section.behaviors, spec.behaviors, "behaviors")) {
    const auto listed = [&](const std::string& b) {
      return std::ranges::find(spec.behaviors, b) != spec.behaviors.end();
    };
    std::erase_if(spec.order, [&](const std::string& b) { return !listed(b); });
    std::erase_if(spec.snow, [&](const auto& binding) { return !listed(binding.second); });
  }
  take(section.order, spec.order, "order");
  take(section.snow, spec.snow, "snow");
}

}  // namespace mba
