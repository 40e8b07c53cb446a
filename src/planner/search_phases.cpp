#include "planner/search_phases.hpp"

#include <fmt/format.h>

#include "planner/phase_registry.hpp"

namespace mba::planner {

std::vector<PhaseSpec> parse_search_phases(std::string_view text) {
  PhaseRegistry standard;
  register_standard_phases(standard);
  return standard.parse(text);
}

std::string to_string(const std::vector<PhaseSpec>& phases) {
  PhaseRegistry standard;
  register_standard_phases(standard);
  std::string out;
  for (const auto& p : phases) {
    if (!out.empty()) out += ',';
    const PhaseRegistry::Kind* kind = standard.find(p.kind);
    out += kind != nullptr && kind->parameter.empty() ? p.kind : fmt::format("{}:{}", p.kind, p.parameter);
  }
  return out;
}

}  // namespace mba::planner
