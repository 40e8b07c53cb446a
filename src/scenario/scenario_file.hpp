#pragma once

#include <filesystem>

#include "scenario/scenario_spec.hpp"

namespace mba {

// Reads a scenario file. Unknown keys, unknown waypoints, requests out of
// time order, missing fields and values of the wrong kind are refused with
// a FileError naming the file, the line and what was expected.
[[nodiscard]] ScenarioSpec load_scenario(const std::filesystem::path& file);

}  // namespace mba
