#include "core/parameters.hpp"

#include <fmt/format.h>
#include <algorithm>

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

}  // namespace

std::string format_value(const ParamValue& value) { return std::visit(ValueFormatter{}, value); }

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
