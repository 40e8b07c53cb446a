#pragma once

#include <filesystem>
#include <string>

#include "nav/gray_image.hpp"
#include "nav/occupancy_grid.hpp"

namespace mba::nav {

// How map_server turns pixels into occupancy (its `mode`).
enum class MapMode { Trinary, Scale, Raw };

// The fields of a ROS map_server YAML file.
struct MapMetadata {
  std::string image;  // relative to the YAML file
  double resolution = 0.05;
  Pose2 origin;
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  MapMode mode = MapMode::Trinary;
};

struct LoadedMap {
  MapMetadata metadata;
  OccupancyGrid grid;
};

// Reads a map_server YAML file and its image. Throws FileError naming the
// file, the field and what was expected.
[[nodiscard]] LoadedMap load_map(const std::filesystem::path& yaml_file);

// Writes `yaml_file` and the image its metadata names (beside it), so that
// load_map gives the same grid back: trinary writes black, white, and for
// unknown a gray midway between the thresholds; scale the pixel that reads
// back as each value; raw the values themselves.
void save_map(const OccupancyGrid& grid, const MapMetadata& metadata, const std::filesystem::path& yaml_file);

// The conversions alone, for tests and tools.
[[nodiscard]] OccupancyGrid grid_from_image(const GrayImage& image, const MapMetadata& metadata);
[[nodiscard]] GrayImage image_from_grid(const OccupancyGrid& grid, const MapMetadata& metadata);

[[nodiscard]] std::string to_string(MapMode mode);

}  // namespace mba::nav
