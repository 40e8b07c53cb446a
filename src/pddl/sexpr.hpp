#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace mba::pddl {

// One node of the S-expression a PDDL text is made of: a symbol or number
// (an atom) or a parenthesised list. Symbols are lower-cased, since PDDL names
// are case-insensitive; every node keeps where it started, for error messages.
struct SExpr {
  bool is_list = false;
  std::string atom;
  std::vector<SExpr> items;
  int line = 0;
  int column = 0;

  [[nodiscard]] bool is_atom() const { return !is_list; }
  [[nodiscard]] bool is_symbol(std::string_view name) const { return !is_list && atom == name; }
  // The list's first item, when it is a symbol ("and", ":action", "at"), else "".
  [[nodiscard]] const std::string& head() const;
};

// Reads the top-level expressions of `text`; `file` names it in errors.
// Throws SyntaxError on an unbalanced parenthesis or an empty text.
std::vector<SExpr> read_sexprs(std::string_view text, const std::string& file);

}  // namespace mba::pddl
