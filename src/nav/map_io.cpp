#include "nav/map_io.hpp"

#include <fmt/format.h>
#include <cmath>
#include <fstream>

#include "io/yaml_file.hpp"

namespace mba::nav {

std::string to_string(MapMode mode) {
  switch (mode) {
    case MapMode::Trinary: return "trinary";
    case MapMode::Scale: return "scale";
    case MapMode::Raw: return "raw";
  }
  return "unknown";
}

namespace {

// The occupancy probability a pixel stands for, as map_server computes it.
double occupancy_of(std::uint8_t pixel, bool negate) {
  const double p = pixel / 255.0;
  return negate ? p : 1.0 - p;
}

std::int8_t value_of(std::uint8_t pixel, const MapMetadata& m) {
  if (m.mode == MapMode::Raw) return static_cast<std::int8_t>(pixel);
  const double p = occupancy_of(pixel, m.negate);
  if (p > m.occupied_thresh) return OccupancyGrid::kOccupied;
  if (p < m.free_thresh) return OccupancyGrid::kFree;
  if (m.mode == MapMode::Trinary) return OccupancyGrid::kUnknown;
  return static_cast<std::int8_t>(std::lround(99.0 * (p - m.free_thresh) / (m.occupied_thresh - m.free_thresh)));
}

// The pixel whose occupancy probability is p.
std::uint8_t pixel_for(double p, bool negate) {
  const double v = negate ? p : 1.0 - p;
  return static_cast<std::uint8_t>(std::clamp(std::lround(v * 255.0), 0L, 255L));
}

std::uint8_t pixel_of(std::int8_t value, const MapMetadata& m) {
  if (m.mode == MapMode::Raw) return static_cast<std::uint8_t>(value);
  if (value == OccupancyGrid::kUnknown) {
    // Midway between the thresholds: unknown in trinary mode. Scale mode
    // has no unknown; it reads this back as a middling occupancy.
    return pixel_for((m.free_thresh + m.occupied_thresh) / 2.0, m.negate);
  }
  if (value >= OccupancyGrid::kOccupied) return pixel_for(1.0, m.negate);
  if (value <= OccupancyGrid::kFree) return pixel_for(0.0, m.negate);
  if (m.mode == MapMode::Trinary) return pixel_for(1.0, m.negate);
  // Scale: search the pixel that reads back as this value (the mapping is
  // monotonic; 256 candidates).
  int best = 0;
  int best_error = 1000;
  for (int px = 0; px < 256; ++px) {
    const int error = std::abs(value_of(static_cast<std::uint8_t>(px), m) - value);
    if (error < best_error) {
      best = px;
      best_error = error;
    }
  }
  return static_cast<std::uint8_t>(best);
}

MapMode parse_mode(const YamlFile& file, const YAML::Node& root) {
  const auto text = file.get_or<std::string>(root, "mode", "trinary", "trinary, scale or raw");
  if (text == "trinary") return MapMode::Trinary;
  if (text == "scale") return MapMode::Scale;
  if (text == "raw") return MapMode::Raw;
  file.fail(root["mode"], fmt::format("mode: expected trinary, scale or raw, got '{}'", text));
}

MapMetadata parse_metadata(const YamlFile& file) {
  const YAML::Node& root = file.root();
  file.require_map(root, "map file");
  file.reject_unknown_keys(root, {"image", "mode", "resolution", "origin", "negate", "occupied_thresh", "free_thresh"},
                           "map file");
  MapMetadata m;
  m.image = file.get<std::string>(root, "image", "the image file name");
  // From a tenth of a millimetre to a hundred metres a cell, and an origin
  // within a thousand kilometres: beyond, a floor's metres lose their
  // precision or a cell holds nothing a robot could find its way in.
  m.resolution = file.get<double>(root, "resolution", "a positive number of metres per cell");
  if (!(m.resolution >= 1e-4 && m.resolution <= 100.0))
    file.fail(root["resolution"], fmt::format("resolution: expected metres per cell from 0.0001 to 100, got {}",
                                              root["resolution"].Scalar()));
  const YAML::Node origin = root["origin"];
  if (!origin) file.fail(root, "missing field 'origin' ([x, y, yaw] in metres and radians)");
  if (!origin.IsSequence() || origin.size() != 3) {
    file.fail(origin, "origin: expected [x, y, yaw] in metres and radians");
  }
  m.origin = {{file.as<double>(origin[0], "origin x", "a number"), file.as<double>(origin[1], "origin y", "a number")},
              file.as<double>(origin[2], "origin yaw", "a number")};
  for (int i = 0; i < 2; ++i)
    if (std::abs(origin[i].as<double>()) > 1e6)
      file.fail(origin[i], fmt::format("origin: expected metres within 1,000 km of 0, got {}", origin[i].Scalar()));
  const int negate = file.get_or<int>(root, "negate", 0, "0 or 1");
  if (negate != 0 && negate != 1) file.fail(root["negate"], "negate: expected 0 or 1");
  m.negate = negate == 1;
  m.occupied_thresh = file.get_or<double>(root, "occupied_thresh", 0.65, "a number between 0 and 1");
  m.free_thresh = file.get_or<double>(root, "free_thresh", 0.196, "a number between 0 and 1");
  if (m.occupied_thresh < 0.0 || m.occupied_thresh > 1.0) {
    file.fail(root["occupied_thresh"], "occupied_thresh: expected a number between 0 and 1");
  }
  if (m.free_thresh < 0.0 || m.free_thresh > 1.0) {
    file.fail(root["free_thresh"], "free_thresh: expected a number between 0 and 1");
  }
  if (m.free_thresh >= m.occupied_thresh) {
    file.fail(root["free_thresh"] ? root["free_thresh"] : root,
              fmt::format("thresholds out of order: free_thresh ({}) must be below occupied_thresh ({})", m.free_thresh,
                          m.occupied_thresh));
  }
  m.mode = parse_mode(file, root);
  return m;
}

}  // namespace

OccupancyGrid grid_from_image(const GrayImage& image, const MapMetadata& metadata) {
  OccupancyGrid grid{image.width, image.height, metadata.resolution, metadata.origin};
  for (int row = 0; row < image.height; ++row) {
    for (int x = 0; x < image.width; ++x) {
      grid.set({x, image.height - 1 - row}, value_of(image.at(x, row), metadata));  // image row 0 is the top
    }
  }
  return grid;
}

GrayImage image_from_grid(const OccupancyGrid& grid, const MapMetadata& metadata) {
  GrayImage image{grid.width(), grid.height(), {}};
  image.pixels.resize(grid.size());
  for (int row = 0; row < grid.height(); ++row) {
    for (int x = 0; x < grid.width(); ++x) {
      image.pixels[static_cast<std::size_t>(row) * static_cast<std::size_t>(grid.width()) +
                   static_cast<std::size_t>(x)] = pixel_of(grid.at({x, grid.height() - 1 - row}), metadata);
    }
  }
  return image;
}

LoadedMap load_map(const std::filesystem::path& yaml_file) {
  const YamlFile file{yaml_file};
  MapMetadata metadata = parse_metadata(file);
  const std::filesystem::path image_path = file.resolve(metadata.image);
  GrayImage image;
  try {
    image = read_gray_image(image_path);
  } catch (const FileError& e) {
    file.fail(file.root()["image"], fmt::format("image: {}", e.what()));
  }
  return {metadata, grid_from_image(image, metadata)};
}

void save_map(const OccupancyGrid& grid, const MapMetadata& metadata, const std::filesystem::path& yaml_file) {
  MapMetadata m = metadata;
  m.resolution = grid.resolution();
  m.origin = grid.origin();
  write_gray_image(image_from_grid(grid, m), yaml_file.parent_path() / m.image);
  std::ofstream out(yaml_file);
  out << fmt::format(
      "image: {}\nresolution: {}\norigin: [{}, {}, {}]\nnegate: {}\noccupied_thresh: {}\nfree_thresh: {}\nmode: {}\n",
      m.image, m.resolution, m.origin.position.x, m.origin.position.y, m.origin.theta, m.negate ? 1 : 0,
      m.occupied_thresh, m.free_thresh, to_string(m.mode));
  if (!out) throw FileError(yaml_file, "cannot write the map file");
}

}  // namespace mba::nav
