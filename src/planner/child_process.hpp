#pragma once

#include <sys/resource.h>

#include <chrono>
#include <filesystem>
#include <stop_token>
#include <string>
#include <string_view>

namespace mba::planner {

struct ProcessOutcome {
  bool started = false;
  int exit_code = -1;  // when it exited by itself
  int signal = 0;      // the signal that ended it, if any
  bool timed_out = false;
  bool cancelled = false;
  double seconds = 0.0;
  std::string error;  // why it could not start
};

// The largest file a child may write (its plan, its output): a planner's
// plans are kilobytes; one that writes gigabytes is stopped by SIGXFSZ.
inline constexpr rlim_t kMaxChildFileBytes = rlim_t{64} << 20;

// Runs `command` with /bin/sh in `directory`, in a process group of its own,
// stdout and stderr to the files given. At the deadline, or when `stop` is
// requested, the whole group gets SIGTERM, then SIGKILL after `grace`: a
// planner that forks helpers (TFD's driver does) cannot outlive the call.
// No file the child writes may grow past kMaxChildFileBytes.
ProcessOutcome run_child_process(const std::string& command, const std::filesystem::path& directory,
                                 const std::filesystem::path& stdout_file, const std::filesystem::path& stderr_file,
                                 std::chrono::steady_clock::time_point deadline, std::stop_token stop,
                                 std::chrono::milliseconds grace = std::chrono::milliseconds(500));

// `path` as one word for /bin/sh, whatever characters it holds.
std::string shell_quoted(const std::filesystem::path& path);

// `text` with every `from` replaced by `to`: how a command template such as
// "popf {domain} {problem}" is filled in.
std::string replace_all(std::string text, std::string_view from, const std::string& to);

}  // namespace mba::planner
