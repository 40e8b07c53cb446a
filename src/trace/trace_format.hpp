#pragma once

#include <span>
#include <string>

#include "core/sources.hpp"
#include "core/task.hpp"
#include "core/task_types.hpp"

namespace mba {

// The paper's notation for one task: letter, then the submitting source's
// abbreviation and the parameters shown in traces: "D(O/p3,p8)", "A(S)".
// Letters and abbreviations come from the registries.
[[nodiscard]] std::string format_task(const Task& task, const TaskTypeRegistry& types, const SourceRegistry& sources);

// One row of a trace table: "04:12  A(S), E(E), G(O/p6)".
[[nodiscard]] std::string format_trace_row(TimePoint time, std::span<const std::string> tasks);

}  // namespace mba
