#pragma once

#include <string_view>

#include "application/application.hpp"
#include "core/task_types.hpp"
#include "nav/waypoints.hpp"

namespace mba::tasks {

// The task types of the framework itself, by name as the DTW knows them:
// the primitive ones the behaviors carry out, and those the motivations
// make (Explore, ProceedTo, Survive's Recharge). What a robot is asked to
// do is the application's (applications/*.yaml).
inline constexpr std::string_view kAvoid = "Avoid";
inline constexpr std::string_view kExplore = "Explore";
inline constexpr std::string_view kGoto = "Goto";
inline constexpr std::string_view kLocalize = "Localize";
inline constexpr std::string_view kProceedTo = "ProceedTo";
inline constexpr std::string_view kRest = "Rest";
inline constexpr std::string_view kWander = "Wander";
inline constexpr std::string_view kRecharge = "Recharge";

// The dock, as a place name in task parameters.
inline constexpr std::string_view kDock = nav::kDockName;

void register_framework_tasks(TaskTypeRegistry& types);

// The framework's types and the application's. Throws FileError naming the
// application file and the line of a type whose name or letter another
// type has.
void register_tasks(TaskTypeRegistry& types, const app::Application& application);

}  // namespace mba::tasks
