#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "io/file_error.hpp"
#include "nav/map_io.hpp"
#include "temp_dir.hpp"

namespace mba::nav {
namespace {

class MapFiles : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name, std::ios::binary) << text;
    return dir / name;
  }
  std::string error_of(const std::filesystem::path& yaml) const {
    try {
      (void)load_map(yaml);
    } catch (const FileError& e) {
      return e.what();
    }
    return "no error";
  }
  test::TempDir dir{"mba-map-test"};  // one per test: ctest runs them in parallel processes
};

GrayImage random_image(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> px(0, 255);
  GrayImage image{w, h, {}};
  for (int i = 0; i < w * h; ++i) image.pixels.push_back(static_cast<std::uint8_t>(px(rng)));
  return image;
}

TEST_F(MapFiles, RoundTripsInEveryModeThroughPgmAndPng) {
  for (MapMode mode : {MapMode::Trinary, MapMode::Scale, MapMode::Raw}) {
    for (const char* image : {"map.pgm", "map.png"}) {
      for (bool negate : {false, true}) {
        MapMetadata m;
        m.image = image;
        m.mode = mode;
        m.negate = negate;
        m.resolution = 0.1;
        m.origin = {{-2.0, 3.5}, 0.0};
        const OccupancyGrid first = grid_from_image(random_image(37, 23, 5), m);
        save_map(first, m, dir / "map.yaml");
        const LoadedMap loaded = load_map(dir / "map.yaml");
        EXPECT_EQ(loaded.grid, first) << to_string(mode) << " " << image << " negate " << negate;
        EXPECT_EQ(loaded.metadata.mode, mode);
        EXPECT_EQ(loaded.grid.origin(), m.origin);
      }
    }
  }
}

TEST_F(MapFiles, ReadsPixelsAsMapServerDoes) {
  // Image row 0 is the top of the map: cell (0, 1) is the top-left pixel.
  const GrayImage image{2, 2, {0, 255, 128, 200}};
  MapMetadata m;
  const OccupancyGrid trinary = grid_from_image(image, m);
  EXPECT_EQ(trinary.at({0, 1}), OccupancyGrid::kOccupied);  // black
  EXPECT_EQ(trinary.at({1, 1}), OccupancyGrid::kFree);      // white
  EXPECT_EQ(trinary.at({0, 0}), OccupancyGrid::kUnknown);   // p = 0.498
  EXPECT_EQ(trinary.at({1, 0}), OccupancyGrid::kUnknown);   // p = 0.216, just above free_thresh
  m.mode = MapMode::Scale;
  const OccupancyGrid scale = grid_from_image(image, m);
  EXPECT_EQ(scale.at({0, 0}), 66);  // 99 * (0.498 - 0.196) / (0.65 - 0.196), rounded
  EXPECT_EQ(scale.at({1, 0}), 4);   // 99 * (0.216 - 0.196) / (0.65 - 0.196), rounded
  m.mode = MapMode::Raw;
  EXPECT_EQ(grid_from_image(image, m).at({0, 0}), static_cast<std::int8_t>(128));
}

TEST_F(MapFiles, ReadsPlainPgm) {
  write("plain.pgm", "P2\n# a comment\n2 1\n15\n0 15\n");
  write("map.yaml", "image: plain.pgm\nresolution: 0.5\norigin: [0, 0, 0]\n");
  const LoadedMap map = load_map(dir / "map.yaml");
  EXPECT_EQ(map.grid.at({0, 0}), OccupancyGrid::kOccupied);
  EXPECT_EQ(map.grid.at({1, 0}), OccupancyGrid::kFree);
  EXPECT_DOUBLE_EQ(map.grid.resolution(), 0.5);
}

TEST_F(MapFiles, RefusesEachKindOfBadFile) {
  write("ok.pgm", std::string{"P5\n2 2\n255\n"} + std::string(4, '\xff'));
  const std::string base = "image: ok.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n";
  struct Case {
    std::string yaml;
    std::string message;
  };
  const std::vector<Case> cases{
      {"resolution: 0.05\norigin: [0, 0, 0]\n", ":1:1: missing field 'image' (the image file name)"},
      {"image: ok.pgm\norigin: [0, 0, 0]\n", ":1:1: missing field 'resolution'"},
      {"image: ok.pgm\nresolution: abc\norigin: [0, 0, 0]\n", ":2:13: resolution: expected a positive number"},
      {"image: ok.pgm\nresolution: -1\norigin: [0, 0, 0]\n",
       ":2:13: resolution: expected metres per cell from 0.0001 to 100, got -1"},
      {"image: ok.pgm\nresolution: 0.05\norigin: [0, 0]\n", ":3:9: origin: expected [x, y, yaw]"},
      {"image: ok.pgm\nresolution: 0.05\norigin: [0, a, 0]\n", ":3:13: origin y: expected a number, got 'a'"},
      {"image: ok.pgm\nresolution: 0.05\n", ":1:1: missing field 'origin'"},
      {"image: none.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n", ":1:8: image: "},
      {"image: garbage.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n", "not a PGM image"},
      {"image: short.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n", "truncated: expected 4 pixels, found 2"},
      {"image: huge.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n", "99999 x 99999 pixels is more than MBA reads"},
      {"image: garbage.png\nresolution: 0.05\norigin: [0, 0, 0]\n", "cannot read the PNG image"},
      {base + "free_thresh: 0.7\n", ":4:14: thresholds out of order: free_thresh (0.7)"},
      {base + "occupied_thresh: 1.5\n", ":4:18: occupied_thresh: expected a number between 0 and 1"},
      {base + "negate: 2\n", ":4:9: negate: expected 0 or 1"},
      {base + "mode: fuzzy\n", ":4:7: mode: expected trinary, scale or raw, got 'fuzzy'"},
      {"- just\n- a list\n", ":1:1: map file: expected a mapping"},
  };
  write("garbage.pgm", "hello world");
  write("garbage.png", "hello world");
  write("short.pgm", "P5\n2 2\n255\n\x01\x02");
  write("huge.pgm", "P5\n99999 99999\n255\n\x01\x02");
  for (const auto& c : cases) {
    const auto yaml = write("bad.yaml", c.yaml);
    const std::string error = error_of(yaml);
    EXPECT_NE(error.find(c.message), std::string::npos) << "for:\n" << c.yaml << "got: " << error;
    EXPECT_EQ(error.rfind(yaml.string(), 0), 0U) << "names the file: " << error;
  }
  EXPECT_EQ(error_of(write("fine.yaml", base)), "no error");
}

TEST(OccupancyGrid, ConvertsBetweenTheMapFrameAndCells) {
  const OccupancyGrid grid{10, 5, 0.5, {{1.0, 2.0}, 0.0}};
  EXPECT_EQ(grid.cell_of({1.1, 2.1}), (Cell{0, 0}));
  EXPECT_EQ(grid.cell_of({5.9, 4.4}), (Cell{9, 4}));
  EXPECT_EQ(grid.cell_of({0.9, 2.1}), std::nullopt);
  EXPECT_EQ(grid.cell_of({1.2e10, 2.1}), std::nullopt) << "far off the map, not an int overflow";
  EXPECT_EQ(grid.cell_of({std::nan(""), 2.1}), std::nullopt);
  EXPECT_EQ(grid.center_of({2, 1}), (Vec2{2.25, 2.75}));
  EXPECT_THROW(OccupancyGrid(0, 5, 0.5), std::invalid_argument);
  EXPECT_THROW(OccupancyGrid(5, 5, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace mba::nav
