#pragma once

#include <vector>

#include "core/motivation.hpp"
#include "motivations/request_inbox.hpp"
#include "motivations/requests.hpp"
#include "motivations/world_model.hpp"
#include "planner/planner_factory.hpp"

namespace mba {

// The paper's seven motivational sources, by name, with their trace
// abbreviations: Survive (S), Obey (O), Explore (E), Rest (R), Select Task
// (ST), Navigate (N), Plan (P). Obey takes the run's requests; Rest, Select
// Task and Navigate the world model. `world` must outlive the motivations.
// `engines`: the planner engines Plan may be given (the standard ones when
// null); it must outlive the motivations.
// With an `inbox`, Obey also takes the requests that arrive while it runs
// (docs/ROS2.md); it must outlive the motivations too.
void register_standard_motivations(MotivationRegistry& registry, const WorldModel& world,
                                   std::vector<UserRequest> requests, const planner::EngineRegistry* engines = nullptr,
                                   RequestInbox* inbox = nullptr);

}  // namespace mba
