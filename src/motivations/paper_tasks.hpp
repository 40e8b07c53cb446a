#pragma once

#include <string_view>

#include "core/task_types.hpp"

namespace mba::tasks {

// The task types of the paper's trials (its nine, and Recharge for the
// low-battery case), by name as the DTW knows them.
inline constexpr std::string_view kAvoid = "Avoid";
inline constexpr std::string_view kDeliver = "Deliver-Message";
inline constexpr std::string_view kExplore = "Explore";
inline constexpr std::string_view kGoto = "Goto";
inline constexpr std::string_view kGuard = "Guard";
inline constexpr std::string_view kLocalize = "Localize";
inline constexpr std::string_view kProceedTo = "ProceedTo";
inline constexpr std::string_view kRest = "Rest";
inline constexpr std::string_view kWander = "Wander";
inline constexpr std::string_view kRecharge = "Recharge";

// Deliver-Message's `stage`: the message is still to get, or to give.
inline constexpr std::string_view kStageGet = "get";
inline constexpr std::string_view kStageGive = "give";

// The dock, as a waypoint name in task parameters.
inline constexpr std::string_view kDock = "dock";

void register_paper_tasks(TaskTypeRegistry& types);

// Whether a type is one of the high-level tasks Select Task chooses among.
[[nodiscard]] bool is_high_level(std::string_view type);

}  // namespace mba::tasks
