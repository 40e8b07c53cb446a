#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "nav/map_io.hpp"

namespace mba::nav {

struct Rect {
  Vec2 min;
  Vec2 max;
};

struct WallSegment {
  Vec2 a;
  Vec2 b;
};

// A map written as a person would describe it: its size, walls as
// segments, furniture as filled boxes, and openings (doorways) cut through
// the walls afterwards. The office map is drawn from one of these, so that
// no binary image is kept without its source.
//
//   image: office.pgm        # the image `draw` writes, beside the map YAML
//   size: [40, 20]           # metres
//   resolution: 0.05
//   wall_thickness: 0.15
//   walls:    [[x1, y1, x2, y2], ...]
//   boxes:    [[x1, y1, x2, y2], ...]
//   openings: [[x1, y1, x2, y2], ...]
struct MapDescription {
  std::string image = "map.pgm";
  Vec2 size;
  double resolution = 0.05;
  double wall_thickness = 0.15;
  std::vector<WallSegment> walls;
  std::vector<Rect> boxes;
  std::vector<Rect> openings;
};

// Throws FileError naming the file, the line and what was expected.
[[nodiscard]] MapDescription load_map_description(const std::filesystem::path& file);
[[nodiscard]] OccupancyGrid draw_map(const MapDescription& description);

}  // namespace mba::nav
