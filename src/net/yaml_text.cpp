#include "net/yaml_text.hpp"

#include <fmt/format.h>

#include <array>
#include <cctype>
#include <cmath>

namespace mba::net {
namespace {

template <class F>
std::string number_text(F value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  std::string s = fmt::format("{}", value);
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}

bool looks_like_number(std::string_view s) {
  std::size_t i = (s.front() == '-' || s.front() == '+') ? 1 : 0;
  if (i == s.size()) return false;
  bool digit = false;
  for (; i < s.size(); ++i) {
    const char c = s[i];
    if (std::isdigit(static_cast<unsigned char>(c)))
      digit = true;
    else if (c != '.' && c != 'e' && c != 'E' && c != '-' && c != '+' && c != '_')
      return false;
  }
  return digit;
}

bool is_yaml_word(std::string_view s) {
  static constexpr std::array words{"true", "false", "yes", "no", "on", "off", "null", "~", ".nan", ".inf", "-.inf"};
  std::string lower;
  for (const char c : s) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* w : words)
    if (lower == w) return true;
  return false;
}

// Plain YAML would read these otherwise than as the same string.
bool needs_quotes(std::string_view s) {
  if (s.empty() || s.front() == ' ' || s.back() == ' ') return true;
  if (std::string_view{"-?:,[]{}#&*!|>'\"%@`"}.find(s.front()) != std::string_view::npos) return true;
  if (s.find(": ") != std::string_view::npos || s.find(" #") != std::string_view::npos || s.back() == ':') return true;
  return looks_like_number(s) || is_yaml_word(s);
}

std::string quoted(std::string_view s) {
  std::string out = "'";
  for (const char c : s) {
    out += c;
    if (c == '\'') out += '\'';
  }
  return out + "'";
}

}  // namespace

std::string python_number(double value) { return number_text(value); }
std::string python_number(float value) { return number_text(value); }

void YamlText::line(std::string_view key, std::string_view value) {
  out_.append(static_cast<std::size_t>(2 * depth_), ' ');
  out_ += key;
  out_ += ':';
  if (!value.empty()) {
    out_ += ' ';
    out_ += value;
  }
  out_ += '\n';
}

void YamlText::item(std::string_view value) {
  out_.append(static_cast<std::size_t>(2 * depth_), ' ');
  out_ += "- ";
  out_ += value;
  out_ += '\n';
}

void YamlText::real(std::string_view key, double value) { line(key, python_number(value)); }
void YamlText::real(std::string_view key, float value) { line(key, python_number(value)); }
void YamlText::integer(std::string_view key, std::int64_t value) { line(key, fmt::format("{}", value)); }
void YamlText::boolean(std::string_view key, bool value) { line(key, value ? "true" : "false"); }

void YamlText::text(std::string_view key, std::string_view value) {
  if (value.find('\n') == std::string_view::npos) {
    line(key, needs_quotes(value) ? quoted(value) : std::string{value});
    return;
  }
  // A literal block keeps PDDL and plans readable; "|-" when the text does
  // not end with a newline.
  const bool final_newline = value.back() == '\n';
  line(key, final_newline ? "|" : "|-");
  if (final_newline) value.remove_suffix(1);
  const std::string indent(static_cast<std::size_t>(2 * depth_ + 2), ' ');
  std::size_t start = 0;
  for (;;) {
    const std::size_t end = value.find('\n', start);
    const std::string_view part = value.substr(start, end == std::string_view::npos ? end : end - start);
    if (!part.empty()) out_ += indent;
    out_ += part;
    out_ += '\n';
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
}

void YamlText::reals(std::string_view key, std::span<const double> values) {
  if (values.empty()) return line(key, "[]");
  line(key, "");
  for (const double v : values) item(python_number(v));
}

void YamlText::reals(std::string_view key, std::span<const float> values) {
  if (values.empty()) return line(key, "[]");
  line(key, "");
  for (const float v : values) item(python_number(v));
}

void YamlText::texts(std::string_view key, const std::vector<std::string>& values) {
  if (values.empty()) return line(key, "[]");
  line(key, "");
  for (const std::string& v : values) item(needs_quotes(v) ? quoted(v) : v);
}

}  // namespace mba::net
