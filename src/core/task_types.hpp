#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/parameters.hpp"

namespace mba {

struct ParamSpec {
  std::string name;
  ParamKind kind = ParamKind::Text;
  bool required = true;
  bool shown_in_trace = false;  // the paper's tables show only some, e.g. G(O/p6)
};

// What a kind of task is: its name, its letter in traces ("G2" for Goto),
// the parameters it takes, and whether a behavior carries it out directly.
struct TaskTypeInfo {
  std::string name;
  std::string letter;
  std::vector<ParamSpec> params;
  bool primitive = false;
  std::string description;
  bool in_trace = true;  // the paper's tables leave out some (Navigate's Goto steps)
};

// The task types a run knows. One instance per run, filled by the
// composition root; never global.
class TaskTypeRegistry {
 public:
  // Throws std::invalid_argument on a duplicate name or letter.
  void add(TaskTypeInfo info);
  [[nodiscard]] const TaskTypeInfo* find(std::string_view name) const;
  // Throws std::out_of_range naming the type and the known ones.
  [[nodiscard]] const TaskTypeInfo& at(std::string_view name) const;
  // In registration order.
  [[nodiscard]] const std::vector<TaskTypeInfo>& all() const { return types_; }

  // Why `params` do not fit the type's declared parameters, or nothing if they do.
  [[nodiscard]] std::optional<std::string> check(std::string_view type, const Parameters& params) const;

 private:
  std::vector<TaskTypeInfo> types_;
};

}  // namespace mba
