#pragma once

// Fuzz inputs go through files, as the parsers read files: one per process,
// rewritten for each input.

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace mba::fuzz {

// The process's folder of inputs, removed when the process ends.
class InputFolder {
 public:
  InputFolder() : path_(std::filesystem::temp_directory_path() / ("mba_fuzz_" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path_);
  }
  InputFolder(const InputFolder&) = delete;
  InputFolder& operator=(const InputFolder&) = delete;
  ~InputFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline std::filesystem::path write_input(const std::uint8_t* data, std::size_t size, const std::string& name) {
  static const InputFolder folder;
  const auto file = folder.path() / name;
  std::ofstream(file, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return file;
}

}  // namespace mba::fuzz
