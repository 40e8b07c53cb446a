#include "application/atom_template.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <sstream>
#include <stdexcept>

namespace mba::app {

AtomTemplate AtomTemplate::parse(std::string_view text) {
  const auto fail = [&](std::string_view why) { throw std::invalid_argument(fmt::format("'{}': {}", text, why)); };
  std::string_view inner = text;
  while (!inner.empty() && std::isspace(static_cast<unsigned char>(inner.front())) != 0) inner.remove_prefix(1);
  while (!inner.empty() && std::isspace(static_cast<unsigned char>(inner.back())) != 0) inner.remove_suffix(1);
  if (inner.size() < 2 || inner.front() != '(' || inner.back() != ')')
    fail("expected an atom in parentheses, as (name arg ...)");
  inner = inner.substr(1, inner.size() - 2);
  std::istringstream words{std::string{inner}};
  AtomTemplate t;
  t.text_ = std::string{text};
  if (!(words >> t.name_)) fail("expected a predicate or function name after '('");
  const auto plain = [](std::string_view s) {
    return !s.empty() && std::ranges::all_of(s, [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '-' || c == '_';
    });
  };
  if (!plain(t.name_)) fail(fmt::format("'{}' is not a PDDL name", t.name_));
  std::ranges::transform(t.name_, t.name_.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (std::string word; words >> word;) {
    if (word.size() >= 2 && word.front() == '{' && word.back() == '}') {
      const std::string slot = word.substr(1, word.size() - 2);
      if (!plain(slot)) fail(fmt::format("'{}' is not a slot: expected {{name}}", word));
      t.args_.push_back({slot, true});
    } else if (plain(word)) {
      std::ranges::transform(word, word.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
      t.args_.push_back({word, false});
    } else {
      fail(fmt::format("'{}' is neither a name nor a {{slot}} (nested atoms are not taken)", word));
    }
  }
  return t;
}

pddl::Atom AtomTemplate::fill(const Fill& value) const {
  pddl::Atom a{name_, {}};
  for (const Argument& arg : args_) a.args.push_back(arg.slot ? value(arg.text) : arg.text);
  return a;
}

std::vector<std::string> AtomTemplate::slots() const {
  std::vector<std::string> out;
  for (const Argument& arg : args_)
    if (arg.slot && std::ranges::find(out, arg.text) == out.end()) out.push_back(arg.text);
  return out;
}

}  // namespace mba::app
