#include "stop_signals.hpp"

#include <pthread.h>
#include <signal.h>

#include <ctime>

namespace mba::cli {

StopSignals::StopSignals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  // Waits in slices, so that the destructor's stop request ends it.
  waiter_ = std::jthread([this, set](std::stop_token done) {
    const timespec slice{0, 100'000'000};
    while (!done.stop_requested()) {
      if (sigtimedwait(&set, nullptr, &slice) > 0) {
        source_.request_stop();
        return;
      }
    }
  });
}

StopSignals::~StopSignals() = default;

}  // namespace mba::cli
