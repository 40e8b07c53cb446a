#include "pddl/model.hpp"

#include <algorithm>
#include <string_view>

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

namespace {

// Through the parents of a named type (not an either).
bool descends(const std::vector<TypedName>& types, const std::string& type, const std::string& ancestor) {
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

}  // namespace

std::vector<std::string> either_members(const std::string& type) {
  constexpr std::string_view prefix = "(either ";
  if (!type.starts_with(prefix) || !type.ends_with(')')) return {type};
  std::vector<std::string> out;
  std::string name;
  for (const char c : std::string_view{type}.substr(prefix.size(), type.size() - prefix.size() - 1)) {
    if (c == ' ') {
      if (!name.empty()) out.push_back(std::move(name));
      name.clear();
    } else {
      name += c;
    }
  }
  if (!name.empty()) out.push_back(std::move(name));
  return out;
}

bool is_subtype(const std::vector<TypedName>& types, const std::string& type, const std::string& ancestor) {
  const std::vector<std::string> wanted = either_members(ancestor);
  return std::ranges::all_of(either_members(type), [&](const std::string& member) {
    return std::ranges::any_of(wanted, [&](const std::string& a) { return descends(types, member, a); });
  });
}

}  // namespace mba::pddl
