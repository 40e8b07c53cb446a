#include "planner/search_phases.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace mba::planner {
namespace {

constexpr std::string_view kExpected =
    "expected hill, beam:WIDTH, greedy:WEIGHT, concurrent:WEIGHT, first:WEIGHT or complete:WEIGHT";

SearchPhase parse_phase(std::string_view text) {
  if (text == "hill") return SearchPhase{SearchPhase::HillClimb, 0.0};
  const auto colon = text.find(':');
  if (colon == std::string_view::npos)
    throw std::invalid_argument(fmt::format("search phase '{}': {}", text, kExpected));
  const std::string_view kind = text.substr(0, colon);
  const std::string_view value = text.substr(colon + 1);
  double number = 0.0;
  const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), number);
  if (error != std::errc{} || end != value.data() + value.size() || !std::isfinite(number))
    throw std::invalid_argument(fmt::format("search phase '{}': '{}' is not a number", text, value));
  if (kind == "beam") {
    if (number < 1.0 || number != std::floor(number))
      throw std::invalid_argument(fmt::format("search phase '{}': a beam width is a whole number from 1", text));
    return SearchPhase{SearchPhase::Beam, number};
  }
  const auto weighted = [&](SearchPhase::Kind k) {
    if (number < 1.0) throw std::invalid_argument(fmt::format("search phase '{}': a weight is at least 1", text));
    return SearchPhase{k, number};
  };
  if (kind == "first") return weighted(SearchPhase::FirstPlan);
  if (kind == "greedy") return weighted(SearchPhase::Greedy);
  if (kind == "concurrent") return weighted(SearchPhase::Concurrent);
  if (kind == "complete") return weighted(SearchPhase::Complete);
  throw std::invalid_argument(fmt::format("search phase '{}': unknown kind '{}'; {}", text, kind, kExpected));
}

}  // namespace

std::vector<SearchPhase> parse_search_phases(std::string_view text) {
  std::vector<SearchPhase> phases;
  while (!text.empty()) {
    const auto comma = text.find(',');
    phases.push_back(parse_phase(text.substr(0, comma)));
    if (comma == std::string_view::npos) break;
    text.remove_prefix(comma + 1);
    if (text.empty()) throw std::invalid_argument("search phases: nothing after the last comma");
  }
  if (phases.empty()) throw std::invalid_argument(fmt::format("search phases: none given; {}", kExpected));
  return phases;
}

std::string to_string(const std::vector<SearchPhase>& phases) {
  std::string out;
  for (const auto& p : phases) {
    if (!out.empty()) out += ',';
    if (p.kind == SearchPhase::HillClimb) {
      out += "hill";
      continue;
    }
    const char* kind = p.kind == SearchPhase::Beam         ? "beam"
                       : p.kind == SearchPhase::FirstPlan  ? "first"
                       : p.kind == SearchPhase::Greedy     ? "greedy"
                       : p.kind == SearchPhase::Concurrent ? "concurrent"
                                                           : "complete";
    out += fmt::format("{}:{}", kind, p.parameter);
  }
  return out;
}

}  // namespace mba::planner
