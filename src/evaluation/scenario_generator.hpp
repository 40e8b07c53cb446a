#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "evaluation/place_distances.hpp"
#include "motivations/requests.hpp"

namespace mba::evaluation {

// What a generated scenario is made to test: each family makes one kind of
// situation in which the choice of what to keep matters (docs/EVALUATION.md).
enum class Family {
  Mixed,                  // a bit of everything, a third all keepable
  OverlapElsewhere,       // Guards whose periods overlap at different places
  OverlapSamePlace,       // Guards at one place that overlap, and others that clash with their union
  ShortGaps,              // gaps between Guards shorter than the drive, or only just long enough
  ShortNotice,            // Guards requested only 30-100 s before they start
  ComesBack,              // a later request makes an earlier-dropped Guard keepable again
  DeliveriesBeforeGuard,  // deliveries requested just before a Guard begins
  Burst,                  // every request at one or two instants
  DayScale,               // 40-60 deliveries and 8-10 Guards over an hour
  ChallengeDay,           // a random day of the AAAI Challenge application (challenge_day_generator.hpp)
};
[[nodiscard]] const char* to_string(Family family);
[[nodiscard]] std::optional<Family> family_named(std::string_view name);
// Every family, Mixed first.
[[nodiscard]] std::vector<Family> all_families();

struct GeneratorOptions {
  std::uint64_t seed = 1;
  Family family = Family::Mixed;
  std::string name;        // default eval-NNNN, the seed in four digits
  double max_speed = 0.5;  // the robot's top speed, m/s
};

// How a generated Guard was made to relate to an earlier one: what the
// scenario tests, written into the file as a comment.
enum class GuardRelation { First, Keepable, ClashByOverlap, ClashByTravel, SameAreaOverlap, Independent };
[[nodiscard]] const char* to_string(GuardRelation relation);

struct GeneratedGuard {
  std::string id;
  GuardRelation relation = GuardRelation::First;
  std::string after;  // the earlier Guard it relates to; empty for the first and independent ones
  bool late = false;  // requested with just enough time to cross the map
};

// A random scenario for the decision-quality evaluation (docs/EVALUATION.md):
// the robot starts at a random waypoint; 1 to 4 Guards of 60 to 300 s, some
// that can all be kept, some that clash (overlapping at different areas, or
// too close in time for the travel between them), sometimes two at the same
// area whose periods overlap; 2 to 8 deliveries requested before and between
// the Guards; every request in the first ten minutes. Every Guard is
// requested at least long enough before its start to cross the map at 0.8
// times the top speed, and a margin, so the first Guard of any chain can be
// reached from anywhere; some only just so (late requests). The duration
// leaves time for every task: the Guards, then all deliveries one after the
// other at 0.3 m/s, and a minute, at most 60 minutes.
struct GeneratedScenario {
  std::string name;
  std::uint64_t seed = 1;
  Family family = Family::Mixed;
  std::string start;  // a waypoint
  double max_speed = 0.5;
  TimePoint duration;
  std::vector<UserRequest> requests;  // in time order
  std::vector<GeneratedGuard> guards;
  int keepable_guards = 0;  // the oracle's bound (guard_oracle.hpp)
};

// The same seed and map give the same scenario on every machine.
[[nodiscard]] GeneratedScenario generate_scenario(const PlaceDistances& map, const GeneratorOptions& options);

// The scenario file's text (the format of docs/SCENARIOS.md), naming the
// waypoints file as `waypoints_ref`.
[[nodiscard]] std::string scenario_yaml(const GeneratedScenario& scenario, const std::string& waypoints_ref);

// Writes `folder/<name>.yaml`, naming the map's waypoints file relative to
// it, and returns the file's path.
std::filesystem::path write_scenario(const GeneratedScenario& scenario, const PlaceDistances& map,
                                     const std::filesystem::path& folder);

}  // namespace mba::evaluation
