#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

namespace mba {

// More than any map, scenario, application or PDDL problem MBA reads (the
// largest IPC problems are a few megabytes): a path to an endless or huge
// input (/dev/zero, a log) is refused instead of read until memory ends.
inline constexpr std::size_t kMaxInputBytes = std::size_t{64} << 20;

// Throws FileError unless `path` names a regular file (after links): a
// device, a pipe or a folder would be read for ever, or not at all.
void require_regular_file(const std::filesystem::path& path);

// A whole file as text. Throws FileError when it cannot be opened, is no
// regular file, or holds more than `max_bytes`.
[[nodiscard]] std::string read_text_file(const std::filesystem::path& path, std::size_t max_bytes = kMaxInputBytes);

}  // namespace mba
