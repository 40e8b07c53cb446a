#include "core/parameters.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>

namespace mba {

ParamKind kind_of(const ParamValue& value) { return static_cast<ParamKind>(value.index()); }

std::string_view to_string(ParamKind kind) {
  switch (kind) {
    case ParamKind::Waypoint: return "waypoint";
    case ParamKind::Point: return "point";
    case ParamKind::Time: return "time";
    case ParamKind::Interval: return "duration";
    case ParamKind::Number: return "number";
    case ParamKind::Text: return "text";
  }
  return "unknown";
}

namespace {

struct ValueFormatter {
  std::string operator()(const WaypointRef& w) const { return w.name; }
  std::string operator()(Vec2 p) const { return fmt::format("({:g},{:g})", p.x, p.y); }
  std::string operator()(TimePoint t) const { return format_mm_ss(t); }
  std::string operator()(Duration d) const { return fmt::format("{:g}s", to_seconds(d)); }
  std::string operator()(double n) const { return fmt::format("{:g}", n); }
  std::string operator()(const std::string& s) const { return s; }
};

struct ExactText {
  std::string operator()(const WaypointRef& w) const { return w.name; }
  std::string operator()(Vec2 p) const { return fmt::format("{},{}", p.x, p.y); }
  std::string operator()(TimePoint t) const { return fmt::format("{}", to_seconds(t)); }
  std::string operator()(Duration d) const { return fmt::format("{}", to_seconds(d)); }
  std::string operator()(double n) const { return fmt::format("{}", n); }
  std::string operator()(const std::string& s) const { return s; }
};

}  // namespace

std::string exact_text(const ParamValue& value) { return std::visit(ExactText{}, value); }

std::string format_value(const ParamValue& value) { return std::visit(ValueFormatter{}, value); }

namespace {

std::optional<double> number_in(std::string_view text) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc{} || end != text.data() + text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

}  // namespace

std::optional<ParamValue> parse_value(ParamKind kind, std::string_view text) {
  switch (kind) {
    case ParamKind::Waypoint:
      if (text.empty()) return std::nullopt;
      return WaypointRef{std::string{text}};
    case ParamKind::Point: {
      const auto comma = text.find(',');
      if (comma == std::string_view::npos) return std::nullopt;
      const auto x = number_in(text.substr(0, comma));
      const auto y = number_in(text.substr(comma + 1));
      if (!x || !y) return std::nullopt;
      return Vec2{*x, *y};
    }
    case ParamKind::Time: {
      const auto t = parse_mission_time(text);
      if (!t) return std::nullopt;
      return *t;
    }
    case ParamKind::Interval: {
      const auto t = parse_mission_time(text);
      if (!t) return std::nullopt;
      return t->time_since_epoch();
    }
    case ParamKind::Number: {
      const auto n = number_in(text);
      if (!n) return std::nullopt;
      return *n;
    }
    case ParamKind::Text: return std::string{text};
  }
  return std::nullopt;
}

std::string_view expected_text(ParamKind kind) {
  switch (kind) {
    case ParamKind::Waypoint: return "a waypoint's name";
    case ParamKind::Point: return "x,y in metres";
    case ParamKind::Time: return "mm:ss or seconds of mission time";
    case ParamKind::Interval: return "seconds, or mm:ss";
    case ParamKind::Number: return "a number";
    case ParamKind::Text: return "a text";
  }
  return "a value";
}

Parameters::Parameters(std::initializer_list<Entry> entries) {
  for (const auto& [name, value] : entries) set(name, value);
}

Parameters& Parameters::set(std::string name, ParamValue value) {
  const auto it = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.first == name; });
  if (it != entries_.end()) {
    it->second = std::move(value);
  } else {
    entries_.emplace_back(std::move(name), std::move(value));
  }
  return *this;
}

const ParamValue* Parameters::find(std::string_view name) const {
  const auto it = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.first == name; });
  return it == entries_.end() ? nullptr : &it->second;
}

}  // namespace mba
