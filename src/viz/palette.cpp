#include "viz/palette.hpp"

#include <array>
#include <functional>
#include <string>
#include <utility>

namespace mba::viz {

namespace {

Colour cycle(std::string_view name) {
  static constexpr std::array<const char*, 6> kCycle{"#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#393b79", "#637939"};
  return {kCycle[stable_hash(name) % kCycle.size()], 1.0};
}

Colour lookup(std::string_view name, std::initializer_list<std::pair<std::string_view, const char*>> table) {
  for (const auto& [key, hex] : table) {
    if (key == name) return {hex, 1.0};
  }
  return cycle(name);
}

}  // namespace

std::size_t stable_hash(std::string_view name) {
  std::size_t h = 0;
  for (char c : name) h = h * 31 + static_cast<unsigned char>(c);
  return h;
}

Colour source_colour(std::string_view source) {
  return lookup(source, {{"Survive", "#d62728"},
                         {"Obey", "#1f77b4"},
                         {"Explore", "#2ca02c"},
                         {"Rest", "#9467bd"},
                         {"Select Task", "#ff7f0e"},
                         {"Navigate", "#17becf"},
                         {"Plan", "#111111"}});
}

Colour behavior_colour(std::string_view behavior) {
  if (behavior.empty()) return {"#aaaaaa", 1.0};
  return lookup(
      behavior,
      {{"Goto", "#1f77b4"}, {"Avoid", "#d62728"}, {"Wander", "#2ca02c"}, {"Rest", "#9467bd"}, {"Move", "#8c564b"}});
}

}  // namespace mba::viz
