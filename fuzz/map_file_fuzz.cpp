// map_server YAML files (with the office's image beside them) and waypoint
// files: anything but a clean FileError is a finding.
#include <filesystem>

#include "fuzz_file.hpp"
#include "io/file_error.hpp"
#include "nav/map_drawing.hpp"
#include "nav/waypoints.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = mba::fuzz::write_input(data, size, "map.yaml");
  const auto image = file.parent_path() / "office.pgm";
  if (!std::filesystem::exists(image)) std::filesystem::copy_file(MBA_SOURCE_DIR "/maps/office.pgm", image);
  const auto office = file.parent_path() / "office.yaml";
  if (!std::filesystem::exists(office)) std::filesystem::copy_file(MBA_SOURCE_DIR "/maps/office.yaml", office);
  try {
    (void)mba::nav::load_map(file);
  } catch (const mba::FileError&) {
  }
  try {
    (void)mba::nav::load_waypoints(file);
  } catch (const mba::FileError&) {
  }
  try {
    const auto d = mba::nav::load_map_description(file);
    if (d.size.x * d.size.y / (d.resolution * d.resolution) < 1e6) (void)mba::nav::draw_map(d);
  } catch (const mba::FileError&) {
  }
  return 0;
}
