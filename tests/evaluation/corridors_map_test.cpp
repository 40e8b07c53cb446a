#include <gtest/gtest.h>

#include <fstream>

#include "evaluation/place_distances.hpp"
#include "nav/map_drawing.hpp"
#include "scenario/scenario_file.hpp"
#include "scenario/scenario_runner.hpp"

namespace mba {
namespace {

const std::filesystem::path kMaps = MBA_SOURCE_DIR "/maps";

std::string bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(CorridorsMap, IsWhatItsDescriptionDraws) {
  const auto out = std::filesystem::temp_directory_path() / "mba_corridors_redraw";
  std::filesystem::create_directories(out);
  const nav::MapDescription d = nav::load_map_description(kMaps / "corridors.draw.yaml");
  nav::MapMetadata m;
  m.image = d.image;
  m.resolution = d.resolution;
  nav::save_map(nav::draw_map(d), m, out / "corridors.yaml");
  EXPECT_EQ(bytes(out / "corridors.yaml"), bytes(kMaps / "corridors.yaml"));
  EXPECT_TRUE(bytes(out / "corridors.pgm") == bytes(kMaps / "corridors.pgm"))
      << "maps/corridors.pgm is stale: run `mba map draw maps/corridors.draw.yaml --out maps/corridors.yaml`";
  std::filesystem::remove_all(out);
}

TEST(CorridorsMap, EveryPlaceReachesEveryOtherAndTheDrivesAreLong) {
  const evaluation::PlaceDistances floor{kMaps / "corridors.waypoints.yaml"};
  ASSERT_EQ(floor.waypoints().size(), 10U);
  std::vector<double> all;
  for (const auto& a : floor.waypoints()) {
    EXPECT_TRUE(floor.metres(a, "dock")) << a;
    for (const auto& b : floor.waypoints()) {
      const auto d = floor.metres(a, b);
      ASSERT_TRUE(d) << a << " to " << b;
      if (a < b) all.push_back(*d);
    }
  }
  ASSERT_EQ(all.size(), 45U);
  std::ranges::sort(all);
  // Long corridors: the median trip over 40 m, the longest over 80 m (the
  // office's longest is under 45 m).
  EXPECT_GT(all[22], 40.0);
  EXPECT_GT(floor.diameter(), 80.0);
}

// The simulator and the localizer drive the long corridors: five deliveries
// all over the floor, with the planner on and off; the planner, carrying
// several messages at once, drives no further than without it.
TEST(CorridorsMap, DeliveriesAreDoneWithAndWithoutThePlanner) {
  const ScenarioSpec spec = load_scenario(MBA_SOURCE_DIR "/tests/evaluation/corridors_deliveries.yaml");
  double driven[2] = {0.0, 0.0};
  for (const bool planner : {true, false}) {
    SCOPED_TRACE(planner ? "planner on" : "planner off");
    RunOptions options;
    options.out = std::filesystem::temp_directory_path() / (planner ? "mba_corridors_on" : "mba_corridors_off");
    options.planner = planner;
    const auto summary = run_scenario(spec, options).summary;
    EXPECT_EQ(summary["collisions"], 0);
    ASSERT_EQ(summary["tasks"].size(), 5U);
    for (const auto& t : summary["tasks"]) EXPECT_EQ(t["status"], "completed") << t["id"];
    EXPECT_LT(summary["longest_standstill_s"].get<double>(), 30.0);
    driven[planner ? 0 : 1] = summary["distance_m"].get<double>();
    std::filesystem::remove_all(options.out);
  }
  EXPECT_LE(driven[0], driven[1]) << "planner on drove " << driven[0] << " m, off " << driven[1] << " m";
}

}  // namespace
}  // namespace mba
