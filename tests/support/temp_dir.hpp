#pragma once

// A folder of a test's own under the system's temporary folder: a unique
// name (mkdtemp), so that two runs of the suite at once, or two tests of
// one run, never write into each other's files, and removed with all it
// holds when this goes. MBA_KEEP_TEST_FILES=1 keeps it, to look at after a
// failure (the test prints where it is).
#include <stdlib.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>

namespace mba::test {

class TempDir {
 public:
  // `prefix`: what the folder's name starts with, to tell whose it is.
  explicit TempDir(std::string_view prefix = "mba") {
    std::string pattern = (std::filesystem::temp_directory_path() / (std::string{prefix} + "-XXXXXX")).string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("cannot make a temporary folder " + pattern);
    path_ = pattern;
  }
  TempDir(TempDir&& other) noexcept : path_(std::exchange(other.path_, {})) {}
  TempDir& operator=(TempDir&& other) noexcept {
    if (this != &other) {
      remove();
      path_ = std::exchange(other.path_, {});
    }
    return *this;
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  ~TempDir() { remove(); }

  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  // Where a path is wanted, it is its path.
  operator const std::filesystem::path&() const { return path_; }  // NOLINT(google-explicit-constructor)
  [[nodiscard]] std::filesystem::path operator/(const std::filesystem::path& name) const { return path_ / name; }

 private:
  void remove() noexcept {
    if (path_.empty()) return;
    if (const char* keep = std::getenv("MBA_KEEP_TEST_FILES"); keep != nullptr && std::string_view{keep} == "1") {
      std::cerr << "kept " << path_.string() << "\n";
      return;
    }
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }

  std::filesystem::path path_;
};

}  // namespace mba::test
