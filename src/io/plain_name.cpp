#include "io/plain_name.hpp"

#include <algorithm>
#include <cctype>

namespace mba {

bool is_plain_name(std::string_view name, const NameRule& rule) {
  if (name.empty() || name.size() > rule.longest) return false;
  if (name.find_first_not_of('.') == std::string_view::npos) return false;  // "." and ".." are folders
  const auto letter = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; };
  if (rule.letter_first && !letter(name.front())) return false;
  return std::ranges::all_of(name, [&](char c) {
    if (rule.lowercase_only && std::isupper(static_cast<unsigned char>(c)) != 0) return false;
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || rule.also.find(c) != std::string_view::npos;
  });
}

}  // namespace mba
