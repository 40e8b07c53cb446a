#pragma once

#include <vector>

#include "core/motivation.hpp"
#include "motivations/requests.hpp"
#include "motivations/world_model.hpp"

namespace mba {

// The paper's seven motivational sources, by name, with their trace
// abbreviations: Survive (S), Obey (O), Explore (E), Rest (R), Select Task
// (ST), Navigate (N), Plan (P). Obey takes the run's requests; Rest, Select
// Task and Navigate the world model. `world` must outlive the motivations.
void register_standard_motivations(MotivationRegistry& registry, const WorldModel& world,
                                   std::vector<UserRequest> requests);

}  // namespace mba
