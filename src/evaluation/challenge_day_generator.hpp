#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "evaluation/place_distances.hpp"

namespace mba::evaluation {

// A random day of the AAAI Challenge application (applications/challenge.yaml)
// on the conference floor: the desk's hours for Register, a talk in one of
// the rooms, one or two Guards, three to six messages, and the battery
// starting anywhere from near the reserve (30 %) to full, on the small
// battery of scenarios/challenge/day.yaml. Every request in the first
// fifteen minutes; each Guard and the talk requested long enough before
// their start to cross the floor at 0.8 times the top speed.
struct ChallengeDayOptions {
  std::uint64_t seed = 1;
  std::filesystem::path application;  // the application file the scenario names
  double max_speed = 0.5;
};

// The scenario file's text; the same seed and map give the same text.
[[nodiscard]] std::string challenge_day_yaml(const PlaceDistances& conference, const ChallengeDayOptions& options,
                                             const std::string& waypoints_ref, const std::string& application_ref);

// Writes `folder/eval-NNNN.yaml` (the seed) and returns its path.
std::filesystem::path write_challenge_day(const PlaceDistances& conference, const ChallengeDayOptions& options,
                                          const std::filesystem::path& folder);

}  // namespace mba::evaluation
