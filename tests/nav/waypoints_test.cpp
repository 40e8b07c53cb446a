#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/file_error.hpp"
#include "nav/map_drawing.hpp"
#include "nav/waypoints.hpp"
#include "temp_dir.hpp"

namespace mba::nav {
namespace {

const std::filesystem::path kMaps = MBA_SOURCE_DIR "/maps";

class WaypointFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    // A 10 m x 5 m map with a wall down the middle.
    OccupancyGrid grid{100, 50, 0.1};
    for (int y = 0; y < 50; ++y) grid.set({50, y}, OccupancyGrid::kOccupied);
    MapMetadata m;
    m.image = "room.pgm";
    m.resolution = 0.1;
    save_map(grid, m, dir / "room.yaml");
  }
  std::string error_of(const std::string& text) const {
    std::ofstream(dir / "w.yaml") << text;
    try {
      (void)load_waypoints(dir / "w.yaml");
    } catch (const FileError& e) {
      return e.what();
    }
    return "no error";
  }
  test::TempDir dir{"mba-waypoints-test"};  // one per test: ctest runs them in parallel processes
};

TEST_F(WaypointFiles, ReadsBothFormsAndTheDock) {
  std::ofstream(dir / "w.yaml") << "map: room.yaml\nwaypoints:\n  a: [1, 1]\n  b: {x: 8, y: 2, yaw: 1.5, radius: 0.8}\n"
                                   "dock: [2, 2, 0]\n";
  const WaypointMap wm = load_waypoints(dir / "w.yaml");
  ASSERT_EQ(wm.waypoints.size(), 2U);
  EXPECT_EQ(wm.waypoints[0].name, "a");
  EXPECT_EQ(wm.at("b").position, (Vec2{8, 2}));
  EXPECT_EQ(wm.at("b").yaw, 1.5);
  EXPECT_DOUBLE_EQ(wm.at("b").radius, 0.8);
  EXPECT_DOUBLE_EQ(wm.at("a").radius, 0.5);
  EXPECT_EQ(wm.dock, (Pose2{{2, 2}, 0}));
  EXPECT_THROW((void)wm.at("c"), std::out_of_range);
  EXPECT_EQ(wm.map.grid.width(), 100);
}

TEST_F(WaypointFiles, RefusesWaypointsInWallsOrOffTheMapWithTheirLine) {
  EXPECT_NE(error_of("map: room.yaml\nwaypoints:\n  a: [1, 1]\n  wall: [5.05, 2]\ndock: [2, 2, 0]\n")
                .find("w.yaml:4:9: waypoint 'wall' at (5.05, 2) is in a wall"),
            std::string::npos);
  EXPECT_NE(error_of("map: room.yaml\nwaypoints:\n  far: [20, 1]\ndock: [2, 2, 0]\n")
                .find("w.yaml:3:8: waypoint 'far' at (20, 1) is off the map"),
            std::string::npos);
  EXPECT_NE(error_of("map: room.yaml\nwaypoints:\n  a: [1, 1]\ndock: [5.0, 1, 0]\n").find("w.yaml:4:7: the dock"),
            std::string::npos);
}

TEST_F(WaypointFiles, RefusesMalformedFiles) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"waypoints:\n  a: [1, 1]\ndock: [2, 2, 0]\n", ":1:1: missing field 'map'"},
      {"map: nowhere.yaml\nwaypoints:\n  a: [1, 1]\ndock: [2, 2, 0]\n", ":1:6: map: "},
      {"map: room.yaml\ndock: [2, 2, 0]\n", "missing field 'waypoints'"},
      {"map: room.yaml\nwaypoints:\n  a: [1]\ndock: [2, 2, 0]\n", ":3:6: waypoint 'a': expected [x, y]"},
      {"map: room.yaml\nwaypoints:\n  a: {x: 1, y: 1, colour: red}\ndock: [2, 2, 0]\n", "unknown key 'colour'"},
      {"map: room.yaml\nwaypoints:\n  a: [1, 1]\n", "missing field 'dock'"},
      {"map: room.yaml\nwaypoints:\n  a: [1, 1]\ndock: [2, 2]\n", ":4:7: dock: expected [x, y, yaw]"},
      {"map: room.yaml\nwaypoints:\n  a: [1, 1]\ndock: [2, 2, 0]\nextra: 1\n",
       ":5:1: waypoints file: unknown key 'extra'"},
      {"map: room.yaml\nwaypoints:\n  a: [1, x]\ndock: [2, 2, 0]\n", "a y: expected a number, got 'x'"},
  };
  for (const auto& [text, message] : cases) {
    const std::string error = error_of(text);
    EXPECT_NE(error.find(message), std::string::npos) << text << "\ngot: " << error;
  }
}

TEST(OfficeMap, IsWhatItsDescriptionDraws) {
  const test::TempDir out{"mba-office-redraw"};
  const MapDescription d = load_map_description(kMaps / "office.draw.yaml");
  MapMetadata m;
  m.image = d.image;
  m.resolution = d.resolution;
  save_map(draw_map(d), m, out / "office.yaml");
  const auto bytes = [](const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(bytes(out / "office.yaml"), bytes(kMaps / "office.yaml"));
  EXPECT_TRUE(bytes(out / "office.pgm") == bytes(kMaps / "office.pgm"))
      << "maps/office.pgm is stale: run `mba map draw maps/office.draw.yaml --out maps/office.yaml`";
  const LoadedMap office = load_map(kMaps / "office.yaml");
  EXPECT_EQ(office.grid.width(), 800);
  EXPECT_EQ(office.grid.height(), 400);
}

TEST(MapDrawing, RefusesSizesThatAreNotAMap) {
  const test::TempDir dir{"mba-tiny-map"};
  const auto file = dir / "tiny.yaml";
  std::ofstream(file) << "size: [0.01, 2]\nresolution: 0.05\n";
  try {
    (void)load_map_description(file);
    FAIL();
  } catch (const FileError& e) {
    EXPECT_NE(std::string{e.what()}.find(":1:7: size: 0.01 x 2 m at 0.05 m a cell is not a map"), std::string::npos)
        << e.what();
  }
}

TEST(MapDrawing, DrawsWallsBoxesAndOpenings) {
  MapDescription d;
  d.size = {2.0, 1.0};
  d.resolution = 0.1;
  d.wall_thickness = 0.1;
  d.walls = {{{0.0, 0.55}, {2.0, 0.55}}};
  d.boxes = {{{1.5, 0.0}, {1.8, 0.2}}};
  d.openings = {{{0.8, 0.4}, {1.2, 0.7}}};
  const OccupancyGrid g = draw_map(d);
  EXPECT_EQ(g.at({0, 5}), OccupancyGrid::kOccupied);
  EXPECT_EQ(g.at({9, 5}), OccupancyGrid::kFree) << "the opening";
  EXPECT_EQ(g.at({15, 0}), OccupancyGrid::kOccupied) << "the box";
  EXPECT_EQ(g.at({0, 0}), OccupancyGrid::kFree);
}

}  // namespace
}  // namespace mba::nav
