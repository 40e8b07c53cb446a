#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mba::app {

// A number an application file works out from named values when a task
// becomes a goal: "{start} - {guard_early}", "max(0.1, {start} + {duration}
// - {now} - 0.05)". Numbers, {names}, + - * /, unary minus, parentheses,
// min(a, b, ...) and max(a, b, ...).
class Expression {
 public:
  using Lookup = std::function<std::optional<double>(std::string_view name)>;

  // Throws std::invalid_argument saying where the text stops making sense.
  static Expression parse(std::string_view text);

  // Throws std::out_of_range naming a name `value` does not know.
  [[nodiscard]] double evaluate(const Lookup& value) const;
  // The names it reads, each once, in the order they first appear.
  [[nodiscard]] const std::vector<std::string>& names() const { return names_; }
  [[nodiscard]] const std::string& text() const { return text_; }

  struct Node;

 private:
  std::shared_ptr<const Node> root_;
  std::string text_;
  std::vector<std::string> names_;
};

}  // namespace mba::app
