#include "io/file_error.hpp"

#include <fmt/format.h>

namespace mba {

namespace {

std::string locate(const std::filesystem::path& file, int line, int column, const std::string& message) {
  if (line <= 0) return fmt::format("{}: {}", file.string(), message);
  if (column <= 0) return fmt::format("{}:{}: {}", file.string(), line, message);
  return fmt::format("{}:{}:{}: {}", file.string(), line, column, message);
}

}  // namespace

FileError::FileError(const std::filesystem::path& file, int line, int column, const std::string& message)
    : std::runtime_error(locate(file, line, column, message)), file_(file), line_(line), reason_(message) {}

}  // namespace mba
