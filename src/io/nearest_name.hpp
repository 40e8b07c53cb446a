#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mba {

// The name among `known` nearest to `name` by edit distance, if it is near
// enough to be a misspelling of it (at most a third of its letters off).
[[nodiscard]] std::optional<std::string> nearest_name(std::string_view name, const std::vector<std::string>& known);

// ", did you mean 'x'?" for the nearest of `known`, or nothing: what an
// error for an unknown name says after the name.
[[nodiscard]] std::string did_you_mean(std::string_view name, const std::vector<std::string>& known);

}  // namespace mba
