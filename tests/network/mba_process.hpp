#pragma once

// A `mba` command in a process of its own, as a user starts it in another
// terminal: the test starts it, talks to it over DDS, and stops it by its pid
// (SIGTERM, or SIGKILL to play a crash); whatever is left at the end of the
// test is killed.
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "spawned_process.hpp"

namespace mba::testing {

class MbaProcess {
 public:
  struct Result {
    int exit_code;
    std::string output;
  };

  // Its stdout and stderr go to `log`.
  MbaProcess(const std::vector<std::string>& args, const std::filesystem::path& log) : process_(with_cli(args), log) {}

  [[nodiscard]] bool running() { return process_.running(); }
  // Sends `signal` and waits for the end: its exit status (0: a clean end).
  int stop(int signal = SIGTERM) { return process_.stop(signal); }
  // Waits for the process to end by itself, up to `timeout`: true if it did.
  bool wait(std::chrono::seconds timeout) { return process_.wait_exit(timeout).has_value(); }
  // Its exit status once it has ended (128 + the signal that ended it); -1 before.
  [[nodiscard]] int exit_code() { return process_.wait_exit(std::chrono::seconds{0}).value_or(-1); }
  [[nodiscard]] std::string output() const { return process_.output(); }

 private:
  static std::vector<std::string> with_cli(const std::vector<std::string>& args) {
    std::vector<std::string> argv{MBA_CLI};
    argv.insert(argv.end(), args.begin(), args.end());
    return argv;
  }

  test::SpawnedProcess process_;
};

}  // namespace mba::testing
