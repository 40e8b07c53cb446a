#include "behaviors/standard_behaviors.hpp"

#include "behaviors/avoid.hpp"
#include "behaviors/goto_point.hpp"
#include "behaviors/localize.hpp"
#include "behaviors/simple_behaviors.hpp"
#include "behaviors/wander.hpp"

namespace mba::behaviors {

void register_standard_behaviors(BehaviorRegistry& registry, const nav::OccupancyGrid& map) {
  registry.add<Move>("Move", {}, "a constant forward velocity");
  registry.add<Rest>("Rest", {}, "stop and stay");
  registry.add<GotoPoint>("Goto", {}, "drive to a point");
  registry.add<Avoid>("Avoid", {}, "slow down, turn away and stop before contact, from the laser");
  registry.add<Wander>("Wander", {}, "random exploration that hits nothing");
  registry.add(
      "Localize", [&map](Settings& s) -> std::unique_ptr<Behavior> { return std::make_unique<Localize>(map, s); }, {},
      "the particle-filter localizer; no motor command");
}

std::vector<std::string> default_subsumption_order() { return {"Avoid", "Rest", "Goto", "Move", "Wander"}; }

}  // namespace mba::behaviors
