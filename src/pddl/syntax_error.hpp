#pragma once

#include <stdexcept>
#include <string>

namespace mba::pddl {

// A PDDL or plan text that cannot be read. what() reads "file:line:column:
// message", as compilers print it, so that editors can jump to the place;
// "file: message" when the problem has no place (a file that cannot be read).
class SyntaxError : public std::runtime_error {
 public:
  SyntaxError(const std::string& file, int line, int column, const std::string& message);

  [[nodiscard]] int line() const { return line_; }
  [[nodiscard]] int column() const { return column_; }

 private:
  int line_;
  int column_;
};

}  // namespace mba::pddl
