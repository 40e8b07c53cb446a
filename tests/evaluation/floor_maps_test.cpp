#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <fstream>

#include "evaluation/place_distances.hpp"
#include "nav/map_drawing.hpp"
#include "scenario/scenario_file.hpp"
#include "scenario/scenario_runner.hpp"
#include "temp_dir.hpp"

namespace mba {
namespace {

const std::filesystem::path kMaps = MBA_SOURCE_DIR "/maps";

std::string bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// Whether maps/<name>.yaml and .pgm are what maps/<name>.draw.yaml draws.
void expect_drawn_from_its_description(const std::string& name) {
  const test::TempDir out{"mba-redraw-" + name};
  const nav::MapDescription d = nav::load_map_description(kMaps / (name + ".draw.yaml"));
  nav::MapMetadata m;
  m.image = d.image;
  m.resolution = d.resolution;
  nav::save_map(nav::draw_map(d), m, out / (name + ".yaml"));
  EXPECT_EQ(bytes(out / (name + ".yaml")), bytes(kMaps / (name + ".yaml")));
  EXPECT_TRUE(bytes(out / (name + ".pgm")) == bytes(kMaps / (name + ".pgm")))
      << "maps/" << name << ".pgm is stale: run `mba map draw maps/" << name << ".draw.yaml --out maps/" << name
      << ".yaml`";
}

// Runs a scenario of five deliveries with the planner on and off: every one
// done, no collision, no long stand; the distance each drove, on first.
std::array<double, 2> expect_deliveries_done(const std::string& scenario) {
  const ScenarioSpec spec = load_scenario(std::filesystem::path{MBA_SOURCE_DIR "/tests/evaluation"} / scenario);
  std::array<double, 2> driven{};
  for (const bool planner : {true, false}) {
    SCOPED_TRACE(planner ? "planner on" : "planner off");
    const test::TempDir out{"mba-" + spec.name + (planner ? "-on" : "-off")};
    RunOptions options;
    options.out = out;
    ScenarioSpec switched = spec;
    set_planner(switched, planner);
    const auto summary = run_scenario(switched, options).summary;
    EXPECT_EQ(summary["collisions"], 0);
    EXPECT_EQ(summary["tasks"].size(), 5U);
    for (const auto& t : summary["tasks"]) EXPECT_EQ(t["status"], "completed") << t["id"];
    EXPECT_LT(summary["longest_standstill_s"].get<double>(), 30.0);
    driven[planner ? 0 : 1] = summary["distance_m"].get<double>();
  }
  return driven;
}

TEST(LabMap, IsWhatItsDescriptionDraws) { expect_drawn_from_its_description("lab"); }

TEST(LabMap, EveryPlaceReachesEveryOther) {
  const evaluation::PlaceDistances lab{kMaps / "lab.waypoints.yaml"};
  ASSERT_EQ(lab.waypoints().size(), 10U);
  for (const auto& a : lab.waypoints()) {
    EXPECT_TRUE(lab.metres(a, "dock")) << a;
    for (const auto& b : lab.waypoints()) EXPECT_TRUE(lab.metres(a, b)) << a << " to " << b;
  }
  // The ring: from the west rooms to the east ones, 30 to 45 m across.
  EXPECT_GT(lab.diameter(), 30.0);
  EXPECT_LT(lab.diameter(), 45.0);
}

// The simulator and the localizer drive the second floor: deliveries into
// every room, round the ring both ways, with the planner on and off.
TEST(LabMap, DeliveriesAreDoneWithAndWithoutThePlanner) { expect_deliveries_done("lab_deliveries.yaml"); }

TEST(CorridorsMap, IsWhatItsDescriptionDraws) { expect_drawn_from_its_description("corridors"); }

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
  const auto driven = expect_deliveries_done("corridors_deliveries.yaml");
  EXPECT_LE(driven[0], driven[1]) << "planner on drove " << driven[0] << " m, off " << driven[1] << " m";
}

}  // namespace
}  // namespace mba
