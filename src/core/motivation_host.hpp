#pragma once

#include <memory>
#include <string>

#include "core/motivation.hpp"
#include "core/percept_buffer.hpp"
#include "core/periodic_module.hpp"

namespace mba {

// Runs one motivation as a periodic module: it gives the motivation a
// context bound to its source each tick, with the latest percepts, and calls
// start() before the first tick.
class MotivationHost {
 public:
  MotivationHost(std::string name, std::unique_ptr<Motivation> motivation, SourceId source, TaskWorkspace& workspace,
                 const PerceptBuffer& percepts);

  [[nodiscard]] PeriodicModule module();
  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] Motivation& motivation() { return *motivation_; }

 private:
  void tick(TimePoint now);

  std::string name_;
  std::unique_ptr<Motivation> motivation_;
  SourceId source_;
  TaskWorkspace& workspace_;
  const PerceptBuffer& percepts_;
  bool started_ = false;
};

}  // namespace mba
