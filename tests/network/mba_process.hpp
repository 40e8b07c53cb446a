#pragma once

// A `mba` command in a process of its own, as a user starts it in another
// terminal: the test starts it, talks to it over DDS, and stops it by its pid
// (SIGTERM, or SIGKILL to play a crash); whatever is left at the end of the
// test is killed.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace mba::testing {

class MbaProcess {
 public:
  struct Result {
    int exit_code;
    std::string output;
  };

  // Its stdout and stderr go to `log`.
  MbaProcess(const std::vector<std::string>& args, const std::filesystem::path& log) : log_(log) {
    std::vector<std::string> argv{MBA_CLI};
    argv.insert(argv.end(), args.begin(), args.end());
    pid_ = fork();
    if (pid_ == 0) {
      const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
      std::vector<char*> c_args;
      for (auto& a : argv) c_args.push_back(a.data());
      c_args.push_back(nullptr);
      execv(c_args[0], c_args.data());
      _exit(127);
    }
  }
  MbaProcess(const MbaProcess&) = delete;
  MbaProcess& operator=(const MbaProcess&) = delete;
  ~MbaProcess() {
    if (running()) stop(SIGKILL);
  }

  [[nodiscard]] pid_t pid() const { return pid_; }
  [[nodiscard]] bool running() {
    if (pid_ <= 0 || exited_) return false;
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      exited_ = true;
      status_ = status;
      return false;
    }
    return true;
  }
  // Sends `signal` and waits for the end; the wait status.
  int stop(int signal = SIGTERM) {
    if (running()) {
      kill(pid_, signal);
      waitpid(pid_, &status_, 0);
      exited_ = true;
    }
    return status_;
  }
  // Waits for the process to end by itself, up to `timeout`: true if it did.
  bool wait(std::chrono::seconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (running()) {
      if (std::chrono::steady_clock::now() > until) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return true;
  }
  [[nodiscard]] int exit_code() const { return WIFEXITED(status_) ? WEXITSTATUS(status_) : -1; }
  [[nodiscard]] std::string output() const {
    std::ifstream in(log_);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

 private:
  std::filesystem::path log_;
  pid_t pid_ = -1;
  bool exited_ = false;
  int status_ = 0;
};

}  // namespace mba::testing
