#pragma once

#include <optional>
#include <string_view>

namespace mba::pddl {

// A PDDL or plan number ("20", "0.5", "-3", "1e3"): finite, the whole text.
std::optional<double> parse_number(std::string_view text);

}  // namespace mba::pddl
