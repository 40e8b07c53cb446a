// Event logs read back for pictures: anything but a clean FileError is a
// finding.
#include "fuzz_file.hpp"
#include "io/file_error.hpp"
#include "viz/run_record.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)mba::viz::read_run(mba::fuzz::write_input(data, size, "events.jsonl"));
  } catch (const mba::FileError&) {
  }
  return 0;
}
