#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

namespace mba::test {

// A program started by a test or a benchmark (posix_spawn: nothing runs
// between fork and exec in this multi-threaded process), its stdout and
// stderr into a file. It leads a process group of its own, so that whatever
// it starts in turn (a planner process, a shell's children) goes with it:
// whatever the caller does, the group is gone when this is, killed and the
// leader waited for. Signals the test sends on purpose go to the leader
// alone, as `kill PID` sends them: stopping its children is its own job.
class SpawnedProcess {
 public:
  // `environment`: NAME=VALUE settings it gets besides (or instead of) this
  // process's own.
  SpawnedProcess(const std::vector<std::string>& args, const std::filesystem::path& output,
                 const std::vector<std::string>& environment = {})
      : output_(output) {
    std::vector<char*> argv;
    argv.reserve(args.size() + 1);
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    std::vector<std::string> settings = environment;
    const auto overridden = [&](std::string_view entry) {
      for (const auto& e : environment)
        if (entry.substr(0, entry.find('=') + 1) == std::string_view{e}.substr(0, e.find('=') + 1)) return true;
      return false;
    };
    for (char** e = environ; *e != nullptr; ++e)
      if (!overridden(*e)) settings.emplace_back(*e);
    std::vector<char*> envp;
    for (auto& e : settings) envp.push_back(e.data());
    envp.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attributes, 0);  // a group of its own, with its pid as the group's id
    if (posix_spawn(&pid_, argv[0], &actions, &attributes, argv.data(), envp.data()) != 0) pid_ = -1;
    posix_spawnattr_destroy(&attributes);
    posix_spawn_file_actions_destroy(&actions);
  }
  SpawnedProcess(const SpawnedProcess&) = delete;
  SpawnedProcess& operator=(const SpawnedProcess&) = delete;
  ~SpawnedProcess() {
    if (!started()) return;
    // The whole group, the leader ended or not: what it started may outlive it.
    ::kill(-pid_, SIGKILL);
    if (running()) (void)wait_exit(std::chrono::seconds{10});
  }

  [[nodiscard]] bool started() const { return pid_ > 0; }
  // Not ended, as far as waitpid tells now.
  [[nodiscard]] bool running() {
    reap();
    return pid_ > 0 && !status_;
  }
  void signal(int sig) {
    if (running()) ::kill(pid_, sig);
  }
  // Sends `sig` and waits for the end (10 s, then SIGKILL): its exit status.
  int stop(int sig = SIGTERM) {
    signal(sig);
    if (const auto status = wait_exit(std::chrono::seconds{10})) return *status;
    ::kill(-pid_, SIGKILL);
    return wait_exit(std::chrono::seconds{10}).value_or(-1);
  }
  // Its exit status (128 + the signal that ended it), once it has ended;
  // nothing if it is still running after `timeout`.
  std::optional<int> wait_exit(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (running()) {
      if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
      std::this_thread::sleep_for(std::chrono::milliseconds{10});
    }
    return status_;
  }
  [[nodiscard]] std::string output() const {
    std::ifstream in(output_);
    return {std::istreambuf_iterator<char>(in), {}};
  }

 private:
  std::filesystem::path output_;
  pid_t pid_ = -1;
  std::optional<int> status_;

  void reap() {
    if (pid_ <= 0 || status_) return;
    int status = 0;
    const pid_t r = waitpid(pid_, &status, WNOHANG);
    if (r == pid_ || r < 0) status_ = r < 0 ? -1 : WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
};

}  // namespace mba::test
