#pragma once

#include <string_view>

namespace mba::planner {

// The text of domains/mba/domain.pddl, built into the library so that a
// run needs no file beside the binary to plan.
std::string_view robot_domain_text();

}  // namespace mba::planner
