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

TEST(LabMap, IsWhatItsDescriptionDraws) {
  const auto out = std::filesystem::temp_directory_path() / "mba_lab_redraw";
  std::filesystem::create_directories(out);
  const nav::MapDescription d = nav::load_map_description(kMaps / "lab.draw.yaml");
  nav::MapMetadata m;
  m.image = d.image;
  m.resolution = d.resolution;
  nav::save_map(nav::draw_map(d), m, out / "lab.yaml");
  EXPECT_EQ(bytes(out / "lab.yaml"), bytes(kMaps / "lab.yaml"));
  EXPECT_TRUE(bytes(out / "lab.pgm") == bytes(kMaps / "lab.pgm"))
      << "maps/lab.pgm is stale: run `mba map draw maps/lab.draw.yaml --out maps/lab.yaml`";
}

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
TEST(LabMap, DeliveriesAreDoneWithAndWithoutThePlanner) {
  const ScenarioSpec spec = load_scenario(MBA_SOURCE_DIR "/tests/evaluation/lab_deliveries.yaml");
  for (const bool planner : {true, false}) {
    SCOPED_TRACE(planner ? "planner on" : "planner off");
    RunOptions options;
    options.out = std::filesystem::temp_directory_path() / (planner ? "mba_lab_on" : "mba_lab_off");
    options.planner = planner;
    const auto summary = run_scenario(spec, options).summary;
    EXPECT_EQ(summary["collisions"], 0);
    ASSERT_EQ(summary["tasks"].size(), 5U);
    for (const auto& t : summary["tasks"]) EXPECT_EQ(t["status"], "completed") << t["id"];
    EXPECT_LT(summary["longest_standstill_s"].get<double>(), 30.0);
  }
}

}  // namespace
}  // namespace mba
