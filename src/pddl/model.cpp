#include "pddl/model.hpp"

#include <algorithm>
#include <string_view>

namespace mba::pddl {

namespace {

// Calls f(predicate, positive) for each atom of `c`, with the polarity it
// has once negations are pushed inwards.
template <typename F>
void for_each_literal(const Condition& c, bool positive, F&& f) {
  switch (c.kind) {
    case ConditionKind::Atom: f(c.atom.name, positive); return;
    case ConditionKind::Not: for_each_literal(c.children[0], !positive, f); return;
    case ConditionKind::Imply:
      for_each_literal(c.children[0], !positive, f);
      for_each_literal(c.children[1], positive, f);
      return;
    default:
      for (const auto& child : c.children) for_each_literal(child, positive, f);
  }
}

}  // namespace

Strata stratify(const std::vector<DerivedPredicate>& rules) {
  Strata s;
  for (const auto& r : rules) s.level[r.head.name] = 0;
  // Each round raises a level or ends; a level past the number of rules
  // can only come from a cycle through a negation.
  for (bool raised = true; raised;) {
    raised = false;
    for (const auto& r : rules) {
      std::size_t& own = s.level[r.head.name];
      for_each_literal(r.body, true, [&](const std::string& predicate, bool positive) {
        const auto it = s.level.find(predicate);
        if (it == s.level.end()) return;
        const std::size_t needed = it->second + (positive ? 0 : 1);
        if (own < needed) {
          own = needed;
          raised = true;
        }
      });
      if (own > rules.size()) {
        s.unstratified = r.head.name;
        return s;
      }
    }
  }
  return s;
}

bool Domain::is_derived(const std::string& predicate) const {
  return std::ranges::any_of(derived, [&](const DerivedPredicate& d) { return d.head.name == predicate; });
}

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
