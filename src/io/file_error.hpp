#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace mba {

// An input file that cannot be used (a map, waypoints, a scenario). what() reads
// "file:line:column: message" (line and column when known), as compilers do.
class FileError : public std::runtime_error {
 public:
  FileError(const std::filesystem::path& file, int line, int column, const std::string& message);
  FileError(const std::filesystem::path& file, const std::string& message) : FileError(file, 0, 0, message) {}

  [[nodiscard]] const std::filesystem::path& file() const { return file_; }
  [[nodiscard]] int line() const { return line_; }
  // What is wrong, without where.
  [[nodiscard]] const std::string& reason() const { return reason_; }

 private:
  std::filesystem::path file_;
  int line_;
  std::string reason_;
};

}  // namespace mba
