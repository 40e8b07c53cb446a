#include "pddl/model.hpp"

#include <algorithm>

namespace mba::pddl {

const Action* Domain::find_action(const std::string& action_name) const {
  const auto it = std::ranges::find(actions, action_name, &Action::name);
  return it == actions.end() ? nullptr : &*it;
}

std::string call_text(const std::string& name, const std::vector<std::string>& args) {
  std::string out = "(" + name;
  for (const auto& a : args) {
    out += ' ';
    out += a;
  }
  out += ')';
  return out;
}

bool is_subtype(const std::vector<TypedName>& types, const std::string& type, const std::string& ancestor) {
  std::string current = type;
  // A type hierarchy is a tree; the bound stops a cycle in a bad domain.
  for (std::size_t step = 0; step <= types.size() + 1; ++step) {
    if (current == ancestor) return true;
    if (current == "object") return false;
    const auto it = std::ranges::find(types, current, &TypedName::name);
    if (it == types.end()) return false;
    current = it->type;
  }
  return false;
}

}  // namespace mba::pddl
