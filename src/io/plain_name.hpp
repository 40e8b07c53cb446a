#pragma once

#include <cstddef>
#include <limits>
#include <string_view>

namespace mba {

// What a name may hold where it becomes a folder, a PDDL object or a word
// of a trace row: ASCII letters and digits, and the characters of `also`.
struct NameRule {
  std::size_t longest = std::numeric_limits<std::size_t>::max();
  std::string_view also = "-_";
  bool letter_first = false;
  bool lowercase_only = false;  // PDDL's names are not case-sensitive
};

// Whether `name` is one word by `rule`: not empty, not only dots.
[[nodiscard]] bool is_plain_name(std::string_view name, const NameRule& rule = {});

}  // namespace mba
