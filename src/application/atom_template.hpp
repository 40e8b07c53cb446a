#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "pddl/model.hpp"

namespace mba::app {

// A PDDL atom with slots an application fills from a task: "(guard-at {id}
// {area})", "(carrying {robot} {id})". An argument is a {slot} or a name
// written as is (a constant of the domain, an object of the world).
class AtomTemplate {
 public:
  using Fill = std::function<std::string(std::string_view slot)>;

  // Throws std::invalid_argument saying what is wrong with the text.
  static AtomTemplate parse(std::string_view text);

  [[nodiscard]] pddl::Atom fill(const Fill& value) const;
  [[nodiscard]] const std::string& predicate() const { return name_; }
  [[nodiscard]] std::size_t arity() const { return args_.size(); }
  // The slots it has, each once, in order.
  [[nodiscard]] std::vector<std::string> slots() const;
  [[nodiscard]] const std::string& text() const { return text_; }

 private:
  struct Argument {
    std::string text;
    bool slot = false;
  };
  std::string name_;
  std::vector<Argument> args_;
  std::string text_;
};

}  // namespace mba::app
