#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "evaluation/eval_case.hpp"
#include "evaluation/place_distances.hpp"
#include "evaluation/scenario_generator.hpp"

namespace mba::evaluation {

// `count` generated scenarios, from seeds first_seed to first_seed + count
// - 1, the maps taken in turn (seed first_seed on maps[0]) and, each time
// round the maps, the next family (so every family meets every map), each
// written into `folder` as <name>.yaml and read back as any scenario file is.
// Challenge days are made on `challenge.conference` with its application,
// whatever the maps.
struct ChallengeWorld {
  const PlaceDistances* conference = nullptr;
  std::filesystem::path application;
};
[[nodiscard]] std::vector<EvalCase> generated_cases(int count, std::uint64_t first_seed,
                                                    const std::vector<PlaceDistances>& maps,
                                                    const std::filesystem::path& folder,
                                                    const std::vector<Family>& families = {Family::Mixed},
                                                    const ChallengeWorld& challenge = {});

// Each scenario file over seeds 1 to `seeds` (named <scenario>-s<seed>).
[[nodiscard]] std::vector<EvalCase> scenario_file_cases(const std::vector<std::filesystem::path>& files, int seeds);

}  // namespace mba::evaluation
