#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "planner/temporal_search.hpp"

namespace mba::planner {

// The built-in planner's search schedule as text, for the command line and
// for experiments: phases separated by commas, each `beam:WIDTH`,
// `greedy:WEIGHT`, `first:WEIGHT` or `complete:WEIGHT`, e.g. "beam:16,first:5,complete:1".
// Throws std::invalid_argument naming the phase and what was expected.
std::vector<SearchPhase> parse_search_phases(std::string_view text);
std::string to_string(const std::vector<SearchPhase>& phases);

}  // namespace mba::planner
