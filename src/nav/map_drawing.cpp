#include "nav/map_drawing.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>

#include "geometry/segment.hpp"
#include "io/yaml_file.hpp"

namespace mba::nav {

namespace {

std::array<double, 4> four_numbers(const YamlFile& file, const YAML::Node& node, const std::string& what) {
  if (!node.IsSequence() || node.size() != 4) file.fail(node, fmt::format("{}: expected [x1, y1, x2, y2]", what));
  return {file.as<double>(node[0], what, "a number"), file.as<double>(node[1], what, "a number"),
          file.as<double>(node[2], what, "a number"), file.as<double>(node[3], what, "a number")};
}

template <class T, class Make>
std::vector<T> list_of(const YamlFile& file, const YAML::Node& root, const char* key, Make make) {
  std::vector<T> items;
  const YAML::Node list = root[key];
  if (!list) return items;
  if (!list.IsSequence()) file.fail(list, fmt::format("{}: expected a list of [x1, y1, x2, y2]", key));
  for (std::size_t i = 0; i < list.size(); ++i) {
    items.push_back(make(four_numbers(file, list[i], fmt::format("{}[{}]", key, i))));
  }
  return items;
}

Rect rect_of(const std::array<double, 4>& v) {
  return {{std::min(v[0], v[2]), std::min(v[1], v[3])}, {std::max(v[0], v[2]), std::max(v[1], v[3])}};
}

// Calls paint(cell) for each cell whose centre lies in the box [lo, hi].
template <class Paint>
void for_cells_in(const OccupancyGrid& grid, Vec2 lo, Vec2 hi, Paint&& paint) {
  const double r = grid.resolution();
  // Clamped in doubles before the casts: a shape far off the map does not fit an int.
  const auto index = [](double v, int limit) {
    return static_cast<int>(std::clamp(v, -1.0, static_cast<double>(limit)));
  };
  const int x0 = std::max(0, index(std::ceil(lo.x / r - 0.5), grid.width()));
  const int y0 = std::max(0, index(std::ceil(lo.y / r - 0.5), grid.height()));
  const int x1 = std::min(grid.width() - 1, index(std::floor(hi.x / r - 0.5), grid.width()));
  const int y1 = std::min(grid.height() - 1, index(std::floor(hi.y / r - 0.5), grid.height()));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) paint(Cell{x, y});
  }
}

}  // namespace

MapDescription load_map_description(const std::filesystem::path& path) {
  const YamlFile file{path};
  const YAML::Node& root = file.root();
  file.require_map(root, "map description");
  file.reject_unknown_keys(root, {"image", "size", "resolution", "wall_thickness", "walls", "boxes", "openings"},
                           "map description");
  MapDescription d;
  d.image = file.get_or<std::string>(root, "image", d.image, "an image file name");
  const YAML::Node size = root["size"];
  if (!size) file.fail(root, "missing field 'size' ([width, height] in metres)");
  if (!size.IsSequence() || size.size() != 2) file.fail(size, "size: expected [width, height] in metres");
  d.size = {file.as<double>(size[0], "width", "a positive number"),
            file.as<double>(size[1], "height", "a positive number")};
  if (!(d.size.x > 0.0 && d.size.y > 0.0)) file.fail(size, "size: expected a positive width and height");
  d.resolution = file.get_or<double>(root, "resolution", d.resolution, "a positive number of metres per cell");
  if (!(d.resolution > 0.0)) file.fail(root["resolution"], "resolution: expected a positive number of metres per cell");
  const double cells = (d.size.x / d.resolution) * (d.size.y / d.resolution);
  if (d.size.x / d.resolution < 1.0 || d.size.y / d.resolution < 1.0 || cells > 4e8) {
    file.fail(size, fmt::format("size: {} x {} m at {} m a cell is not a map (1 to 400 million cells)", d.size.x,
                                d.size.y, d.resolution));
  }
  d.wall_thickness = file.get_or<double>(root, "wall_thickness", d.wall_thickness, "a positive number of metres");
  d.walls = list_of<WallSegment>(file, root, "walls", [](const auto& v) {
    return WallSegment{{v[0], v[1]}, {v[2], v[3]}};
  });
  d.boxes = list_of<Rect>(file, root, "boxes", rect_of);
  d.openings = list_of<Rect>(file, root, "openings", rect_of);
  return d;
}

OccupancyGrid draw_map(const MapDescription& d) {
  const int width = static_cast<int>(std::lround(d.size.x / d.resolution));
  const int height = static_cast<int>(std::lround(d.size.y / d.resolution));
  OccupancyGrid grid{width, height, d.resolution, {}, OccupancyGrid::kFree};
  const double half = d.wall_thickness / 2.0;
  for (const auto& w : d.walls) {
    const Vec2 lo{std::min(w.a.x, w.b.x) - half, std::min(w.a.y, w.b.y) - half};
    const Vec2 hi{std::max(w.a.x, w.b.x) + half, std::max(w.a.y, w.b.y) + half};
    for_cells_in(grid, lo, hi, [&](Cell c) {
      if (distance_to_segment(grid.center_of(c), w.a, w.b) <= half) grid.set(c, OccupancyGrid::kOccupied);
    });
  }
  for (const auto& b : d.boxes)
    for_cells_in(grid, b.min, b.max, [&](Cell c) { grid.set(c, OccupancyGrid::kOccupied); });
  for (const auto& o : d.openings) for_cells_in(grid, o.min, o.max, [&](Cell c) { grid.set(c, OccupancyGrid::kFree); });
  return grid;
}

}  // namespace mba::nav
