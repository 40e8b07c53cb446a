#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "geometry/mission_time.hpp"
#include "geometry/vec2.hpp"

namespace mba {

// A named place on the robot's map ("p6"); kept apart from free text so that
// a trace or a planner knows it names a location.
struct WaypointRef {
  std::string name;
  friend bool operator==(const WaypointRef&, const WaypointRef&) = default;
};

using ParamValue = std::variant<WaypointRef, Vec2, TimePoint, Duration, double, std::string>;

enum class ParamKind { Waypoint, Point, Time, Interval, Number, Text };  // Interval: a Duration

[[nodiscard]] ParamKind kind_of(const ParamValue& value);
[[nodiscard]] std::string_view to_string(ParamKind kind);
// The short text of a value, as the trace prints it: "p6", "(1.5,2)", "08:00", "200s".
[[nodiscard]] std::string format_value(const ParamValue& value);
// A value of `kind` from the text a user types: a waypoint's name, "x,y",
// a time as mm:ss or seconds of mission time, a duration in seconds (or
// mm:ss), a number, any text. Nothing when the text is not of that kind.
[[nodiscard]] std::optional<ParamValue> parse_value(ParamKind kind, std::string_view text);
// The text parse_value reads back as the same value, by its kind: times
// and durations in seconds, numbers in full (a request sent as text).
[[nodiscard]] std::string exact_text(const ParamValue& value);
// What parse_value expects of a kind, for an error message.
[[nodiscard]] std::string_view expected_text(ParamKind kind);

// Named, typed parameters of a task or a behavior, in the order they were
// given (the trace prints them in that order).
class Parameters {
 public:
  using Entry = std::pair<std::string, ParamValue>;

  Parameters() = default;
  Parameters(std::initializer_list<Entry> entries);

  // Sets a value, replacing any earlier value of the same name in place.
  Parameters& set(std::string name, ParamValue value);
  [[nodiscard]] const ParamValue* find(std::string_view name) const;
  template <class T>
  [[nodiscard]] const T* get(std::string_view name) const {
    const ParamValue* v = find(name);
    return v ? std::get_if<T>(v) : nullptr;
  }
  [[nodiscard]] bool empty() const { return entries_.empty(); }
  [[nodiscard]] std::size_t size() const { return entries_.size(); }
  [[nodiscard]] auto begin() const { return entries_.begin(); }
  [[nodiscard]] auto end() const { return entries_.end(); }

  friend bool operator==(const Parameters&, const Parameters&) = default;

 private:
  std::vector<Entry> entries_;
};

}  // namespace mba
