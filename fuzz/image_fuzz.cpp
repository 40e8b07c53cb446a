// PGM and PNG images: anything but a clean FileError is a finding.
#include "fuzz_file.hpp"
#include "io/file_error.hpp"
#include "nav/gray_image.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  for (const char* name : {"input.pgm", "input.png"}) {
    try {
      const auto image = mba::nav::read_gray_image(mba::fuzz::write_input(data, size, name));
      if (image.pixels.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height)) {
        __builtin_trap();
      }
    } catch (const mba::FileError&) {
    }
  }
  return 0;
}
