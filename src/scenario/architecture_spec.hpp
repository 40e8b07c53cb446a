#pragma once

#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "application/architecture_section.hpp"

namespace mba {

// Which parts a robot has and how they are wired, as data: the
// motivations, in the order they tick when due at one instant; the
// behaviors, in the order they run in each cycle (Localize first, so that
// its estimate reaches the others in the same cycle); the subsumption
// order, highest first; and SNOW's bindings of task types to behaviors.
// An application's `architecture:` section gives it, and a scenario's
// over that (docs/APPLICATIONS.md, docs/SCENARIOS.md); the names are those the registries know, the standard parts' and
// any a program registers (docs/EXTENDING.md).
struct ArchitectureSpec {
  std::vector<std::string> motivations;
  std::vector<std::string> behaviors;
  std::vector<std::string> order;
  std::vector<std::pair<std::string, std::string>> snow;  // task type, behavior
};

// The paper's robot: its seven motivations, its six behaviors, Avoid over
// Rest over Goto over Move over Wander, and each framework task type
// bound to the behavior of its name.
[[nodiscard]] ArchitectureSpec paper_architecture();

// Where a file gave each list of the architecture ("architecture",
// "architecture.motivations", ...), for errors found when a run makes the parts.
using ArchitecturePlaces = std::map<std::string, app::FilePlace, std::less<>>;

// `section` laid over `spec`: each list it gives replaces spec's, and the
// behaviors it lists drop the others from spec's order and bindings (what
// it does not say of the behaviors it keeps stays as it was).
void lay_over(ArchitectureSpec& spec, const app::ArchitectureSection& section, ArchitecturePlaces& places);

}  // namespace mba
