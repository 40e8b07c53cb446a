// Scenario files: anything but a clean FileError is a finding.
#include "fuzz_file.hpp"
#include "io/file_error.hpp"
#include "scenario/scenario_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The waypoints are the office's, so that inputs reach past the header.
  std::string text = "waypoints: " MBA_SOURCE_DIR "/maps/office.waypoints.yaml\n";
  text.append(reinterpret_cast<const char*>(data), size);
  try {
    (void)mba::load_scenario(
        mba::fuzz::write_input(reinterpret_cast<const std::uint8_t*>(text.data()), text.size(), "scenario.yaml"));
  } catch (const mba::FileError&) {
  }
  return 0;
}
