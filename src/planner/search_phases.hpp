#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "planner/search_options.hpp"

namespace mba::planner {

// The built-in planner's search schedule as text, for the command line and
// for experiments: phases of the standard kinds (register_standard_phases)
// separated by commas, each `hill`, `beam:WIDTH`, `greedy:WEIGHT`,
// `concurrent:WEIGHT`, `first:WEIGHT` or `complete:WEIGHT`, e.g.
// "beam:16,first:5,complete:1". Throws std::invalid_argument naming the
// phase and what was expected.
std::vector<PhaseSpec> parse_search_phases(std::string_view text);
std::string to_string(const std::vector<PhaseSpec>& phases);

}  // namespace mba::planner
