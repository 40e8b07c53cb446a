#include "pddl/syntax_error.hpp"

#include <fmt/format.h>

namespace mba::pddl {

SyntaxError::SyntaxError(const std::string& file, int line, int column, const std::string& message)
    : std::runtime_error(line > 0 ? fmt::format("{}:{}:{}: {}", file, line, column, message)
                                  : fmt::format("{}: {}", file, message)),
      line_(line),
      column_(column) {}

}  // namespace mba::pddl
