#include "planner/child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <thread>

namespace mba::planner {
namespace {

using Clock = std::chrono::steady_clock;

// Waits for the child until `until`; true when it has been reaped.
bool reap(pid_t pid, int& status, Clock::time_point until, const std::stop_token* stop) {
  while (true) {
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) return true;
    if (r < 0 && errno != EINTR) return true;  // nothing left to wait for
    if (Clock::now() >= until || (stop != nullptr && stop->stop_requested())) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

}  // namespace

ProcessOutcome run_child_process(const std::string& command, const std::filesystem::path& directory,
                                 const std::filesystem::path& stdout_file, const std::filesystem::path& stderr_file,
                                 Clock::time_point deadline, std::stop_token stop, std::chrono::milliseconds grace) {
  ProcessOutcome out;
  const auto began = Clock::now();
  // Everything the child needs is prepared before fork: after it, in a
  // threaded parent, only async-signal-safe calls are allowed.
  const std::string dir = directory.string();
  const std::string out_path = stdout_file.string();
  const std::string err_path = stderr_file.string();
  const pid_t pid = fork();
  if (pid < 0) {
    out.error = std::string("fork failed: ") + std::strerror(errno);
    return out;
  }
  if (pid == 0) {
    setpgid(0, 0);
    // No file it writes grows past the cap: a planner that floods its plan
    // file is stopped (SIGXFSZ) before it fills the disk.
    const rlimit cap{kMaxChildFileBytes, kMaxChildFileBytes};
    setrlimit(RLIMIT_FSIZE, &cap);
    const int o = open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int in = open("/dev/null", O_RDONLY);
    if (o < 0 || e < 0 || in < 0 || chdir(dir.c_str()) != 0) _exit(127);
    dup2(in, STDIN_FILENO);
    dup2(o, STDOUT_FILENO);
    dup2(e, STDERR_FILENO);
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  setpgid(pid, pid);  // also here, so that the group exists before any kill
  out.started = true;
  int status = 0;
  if (!reap(pid, status, deadline, &stop)) {
    out.cancelled = stop.stop_requested();
    out.timed_out = !out.cancelled;
    kill(-pid, SIGTERM);
    if (!reap(pid, status, Clock::now() + grace, nullptr)) {
      kill(-pid, SIGKILL);
      reap(pid, status, Clock::time_point::max(), nullptr);
    }
  }
  kill(-pid, SIGKILL);  // helpers the planner left behind in its group
  if (WIFEXITED(status)) {
    out.exit_code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    out.signal = WTERMSIG(status);
  }
  out.seconds = std::chrono::duration<double>(Clock::now() - began).count();
  return out;
}

std::string shell_quoted(const std::filesystem::path& path) {
  return fmt::format("'{}'", replace_all(path.string(), "'", "'\\''"));
}

std::string replace_all(std::string text, std::string_view from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

}  // namespace mba::planner
