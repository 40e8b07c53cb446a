#include "evaluation/case_sets.hpp"

#include <fmt/format.h>

#include "evaluation/challenge_day_generator.hpp"
#include "evaluation/scenario_generator.hpp"
#include "scenario/scenario_file.hpp"

namespace mba::evaluation {

std::vector<EvalCase> generated_cases(int count, std::uint64_t first_seed, const std::vector<PlaceDistances>& maps,
                                      const std::filesystem::path& folder, const std::vector<Family>& families,
                                      const ChallengeWorld& challenge) {
  std::vector<EvalCase> cases;
  for (int i = 0; i < count && !maps.empty() && !families.empty(); ++i) {
    const auto at = static_cast<std::size_t>(i);
    const PlaceDistances& map = maps[at % maps.size()];
    const Family family = families[at / maps.size() % families.size()];
    const std::uint64_t seed = first_seed + static_cast<std::uint64_t>(i);
    if (family == Family::ChallengeDay) {
      if (challenge.conference == nullptr) throw std::invalid_argument("challenge days need the conference floor");
      const auto file = write_challenge_day(*challenge.conference, {seed, challenge.application}, folder);
      const ScenarioSpec spec = load_scenario(file);
      cases.push_back(make_case(spec.name, spec, std::nullopt, *challenge.conference));
      cases.back().family = to_string(family);
      continue;
    }
    const GeneratedScenario s = generate_scenario(map, {.seed = seed, .family = family});
    const auto file = write_scenario(s, map, folder);
    cases.push_back(make_case(s.name, load_scenario(file), std::nullopt, map));
    cases.back().family = to_string(family);
  }
  return cases;
}

std::vector<EvalCase> scenario_file_cases(const std::vector<std::filesystem::path>& files, int seeds) {
  std::vector<EvalCase> cases;
  for (const auto& file : files) {
    const ScenarioSpec spec = load_scenario(file);
    const PlaceDistances map{spec.waypoints};
    for (int seed = 1; seed <= seeds; ++seed) {
      cases.push_back(make_case(fmt::format("{}-s{}", spec.name, seed), spec, static_cast<std::uint64_t>(seed), map));
    }
  }
  return cases;
}

}  // namespace mba::evaluation
