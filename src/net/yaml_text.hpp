#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace mba::net {

// Writes a message as `ros2 topic echo` prints it: "key: value" lines,
// nested messages indented by two spaces, arrays as "- item" lines (or []),
// numbers as Python writes them (1.0, .nan), strings quoted only when plain
// YAML would misread them, and text of several lines as a literal block.
class YamlText {
 public:
  void real(std::string_view key, double value);
  void real(std::string_view key, float value);
  void integer(std::string_view key, std::int64_t value);
  void boolean(std::string_view key, bool value);
  void text(std::string_view key, std::string_view value);

  void reals(std::string_view key, std::span<const double> values);
  void reals(std::string_view key, std::span<const float> values);
  void texts(std::string_view key, const std::vector<std::string>& values);

  // A nested message: its fields, written by `body`, one level deeper.
  template <class Body>
  void nested(std::string_view key, Body&& body) {
    line(key, "");
    ++depth_;
    body();
    --depth_;
  }

  [[nodiscard]] const std::string& str() const { return out_; }

 private:
  void line(std::string_view key, std::string_view value);
  void item(std::string_view value);

  std::string out_;
  int depth_ = 0;
};

// How Python (and so ros2 topic echo) writes a number: the shortest text
// that reads back the same, with ".0" on whole numbers; YAML's .nan, .inf.
[[nodiscard]] std::string python_number(double value);
[[nodiscard]] std::string python_number(float value);

}  // namespace mba::net
