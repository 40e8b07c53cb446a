#include "planner/phase_registry.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <stdexcept>

#include "planner/beam_phase.hpp"
#include "planner/best_first_phases.hpp"
#include "planner/hill_climb_phase.hpp"

namespace mba::planner {

void PhaseRegistry::add(Kind kind) {
  if (find(kind.name) != nullptr)
    throw std::invalid_argument(fmt::format("search phase '{}' is already registered", kind.name));
  kinds_.push_back(std::move(kind));
}

const PhaseRegistry::Kind* PhaseRegistry::find(std::string_view name) const {
  for (const auto& k : kinds_)
    if (k.name == name) return &k;
  return nullptr;
}

std::string PhaseRegistry::names() const {
  std::string out;
  for (std::size_t i = 0; i < kinds_.size(); ++i) {
    if (i > 0) out += i + 1 == kinds_.size() ? " or " : ", ";
    out += kinds_[i].parameter.empty() ? kinds_[i].name : fmt::format("{}:{}", kinds_[i].name, kinds_[i].parameter);
  }
  return out;
}

PhaseSpec PhaseRegistry::parse_phase(std::string_view text) const {
  const auto colon = text.find(':');
  const std::string_view name = text.substr(0, colon);
  const Kind* kind = find(name);
  if (colon == std::string_view::npos) {
    if (kind != nullptr && kind->parameter.empty()) return PhaseSpec{kind->name, 0.0};
    throw std::invalid_argument(fmt::format("search phase '{}': expected {}", text, names()));
  }
  if (kind == nullptr)
    throw std::invalid_argument(fmt::format("search phase '{}': unknown kind '{}'; expected {}", text, name, names()));
  if (kind->parameter.empty())
    throw std::invalid_argument(fmt::format("search phase '{}': {} takes no parameter", text, name));
  const std::string_view value = text.substr(colon + 1);
  double number = 0.0;
  const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), number);
  if (error != std::errc{} || end != value.data() + value.size() || !std::isfinite(number))
    throw std::invalid_argument(fmt::format("search phase '{}': '{}' is not a number", text, value));
  if (kind->check)
    if (const auto wrong = kind->check(number))
      throw std::invalid_argument(fmt::format("search phase '{}': {}", text, *wrong));
  return PhaseSpec{kind->name, number};
}

std::vector<PhaseSpec> PhaseRegistry::parse(std::string_view text) const {
  std::vector<PhaseSpec> phases;
  while (!text.empty()) {
    const auto comma = text.find(',');
    phases.push_back(parse_phase(text.substr(0, comma)));
    if (comma == std::string_view::npos) break;
    text.remove_prefix(comma + 1);
    if (text.empty()) throw std::invalid_argument("search phases: nothing after the last comma");
  }
  if (phases.empty()) throw std::invalid_argument(fmt::format("search phases: none given; expected {}", names()));
  return phases;
}

std::unique_ptr<SearchPhase> PhaseRegistry::make(const PhaseSpec& spec) const {
  const Kind* kind = find(spec.kind);
  if (kind == nullptr)
    throw std::invalid_argument(fmt::format("unknown search phase '{}' (expected {})", spec.kind, names()));
  return kind->make(spec.parameter);
}

void register_standard_phases(PhaseRegistry& registry) {
  const auto weight = [](double w) -> std::optional<std::string> {
    if (w < 1.0) return "a weight is at least 1";
    return std::nullopt;
  };
  registry.add({"hill", "", "enforced hill climbing over helpful actions, until a first plan", {}, [](double) {
                  return std::make_unique<HillClimbPhase>();
                }});
  registry.add({"beam", "WIDTH", "the WIDTH best states per depth, bounded by the best plan",
                [](double width) -> std::optional<std::string> {
                  if (width < 1.0 || width != std::floor(width)) return "a beam width is a whole number from 1";
                  return std::nullopt;
                },
                [](double width) { return std::make_unique<BeamPhase>(static_cast<std::size_t>(width)); }});
  registry.add({"greedy", "WEIGHT", "by actions, letting each end before the next, until no better plan", weight,
                [](double w) { return std::make_unique<ByActionsPhase>(w, Guidance::ActionsWithPending); }});
  registry.add({"concurrent", "WEIGHT", "by actions still to start, side by side, until no better plan", weight,
                [](double w) { return std::make_unique<ByActionsPhase>(w, Guidance::ActionsToStart); }});
  registry.add({"first", "WEIGHT", "by time, until a first plan", weight,
                [](double w) { return std::make_unique<FirstPlanPhase>(w); }});
  registry.add({"complete", "WEIGHT", "by time, to the end of the space", weight,
                [](double w) { return std::make_unique<CompletePhase>(w); }});
}

}  // namespace mba::planner
