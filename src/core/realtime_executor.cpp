#include "core/realtime_executor.hpp"

#include <fmt/format.h>
#include <stdexcept>

namespace mba {

RealTimeExecutor::~RealTimeExecutor() {
  stop_source_.request_stop();
  wake_.notify_all();
  threads_.clear();  // join before the members the threads use are destroyed
}

void RealTimeExecutor::add(PeriodicModule module) {
  if (running()) throw std::logic_error("RealTimeExecutor::add after start");
  if (module.period <= Duration::zero()) {
    throw std::invalid_argument(fmt::format("module '{}': period must be positive", module.name));
  }
  if (module.phase < Duration::zero()) {
    throw std::invalid_argument(fmt::format("module '{}': phase must not be negative", module.name));
  }
  if (!module.tick) throw std::invalid_argument(fmt::format("module '{}' has no tick", module.name));
  modules_.push_back(std::move(module));
}

void RealTimeExecutor::start() {
  if (running()) throw std::logic_error("RealTimeExecutor already started");
  stop_source_ = std::stop_source{};
  for (const auto& m : modules_) {
    threads_.emplace_back([this, &m, stop = stop_source_.get_token()] { run(stop, m); });
  }
}

void RealTimeExecutor::run(std::stop_token stop, const PeriodicModule& module) {
  TimePoint next = clock_.now() + module.phase;
  while (!stop.stop_requested()) {
    {
      std::unique_lock lock(mutex_);
      const auto wait = std::chrono::duration_cast<std::chrono::nanoseconds>(next - clock_.now());
      if (wait > std::chrono::nanoseconds::zero()) wake_.wait_for(lock, stop, wait, [] { return false; });
      if (stop.stop_requested()) break;
    }
    try {
      module.tick(clock_.now());
    } catch (...) {
      fail(std::current_exception());
      return;
    }
    next += module.period;
    if (const TimePoint now = clock_.now(); next < now) next = now;
  }
}

void RealTimeExecutor::fail(std::exception_ptr error) {
  {
    const std::lock_guard lock(mutex_);
    if (!error_) error_ = std::move(error);
  }
  stop_source_.request_stop();
  wake_.notify_all();
}

void RealTimeExecutor::stop() {
  stop_source_.request_stop();
  wake_.notify_all();
  threads_.clear();  // joins
  std::exception_ptr error;
  {
    const std::lock_guard lock(mutex_);
    std::swap(error, error_);
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace mba
