#pragma once

#include "pddl/ground_task.hpp"

namespace mba::planner {

// Whether `effect` can ever help make `condition` true: it changes a fluent
// the condition reads, in the direction the condition needs (or in a
// direction that cannot be told, as an assignment's). A condition that does
// not hold can only come to hold by such an effect, which is what lets a
// relaxation treat it as a fact with these achievers and stay optimistic.
[[nodiscard]] bool may_make_true(const pddl::NumericEffect& effect, const pddl::NumericCondition& condition);

}  // namespace mba::planner
