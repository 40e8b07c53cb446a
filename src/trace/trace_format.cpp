#include "trace/trace_format.hpp"

#include <fmt/format.h>

namespace mba {

std::string format_task(const Task& task, const TaskTypeRegistry& types, const SourceRegistry& sources) {
  const TaskTypeInfo& type = types.at(task.type);
  std::string text = fmt::format("{}({}", type.letter, sources.info(task.source).abbreviation);
  char separator = '/';
  for (const auto& spec : type.params) {
    if (!spec.shown_in_trace) continue;
    const ParamValue* value = task.params.find(spec.name);
    if (value == nullptr) continue;
    text += separator;
    text += format_value(*value);
    separator = ',';
  }
  text += ')';
  return text;
}

std::string format_trace_row(TimePoint time, std::span<const std::string> tasks) {
  return fmt::format("{}  {}", format_mm_ss(time), fmt::join(tasks, ", "));
}

}  // namespace mba
