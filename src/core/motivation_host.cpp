#include "core/motivation_host.hpp"

#include <fmt/format.h>
#include <stdexcept>

namespace mba {

MotivationHost::MotivationHost(std::string name, std::unique_ptr<Motivation> motivation, SourceId source,
                               TaskWorkspace& workspace, const PerceptBuffer& percepts)
    : name_(std::move(name)),
      motivation_(std::move(motivation)),
      source_(source),
      workspace_(workspace),
      percepts_(percepts) {
  if (!motivation_) throw std::invalid_argument(fmt::format("motivation '{}' is null", name_));
  if (workspace.sources().info(source).kind != motivation_->kind()) {
    throw std::invalid_argument(fmt::format("motivation '{}' is {} but its source is registered as {}", name_,
                                            to_string(motivation_->kind()),
                                            to_string(workspace.sources().info(source).kind)));
  }
}

PeriodicModule MotivationHost::module() {
  return {name_, motivation_->period(), [this](TimePoint now) { tick(now); }, {}};
}

void MotivationHost::tick(TimePoint now) {
  const Percepts percepts = percepts_.latest();
  MotivationContext context{workspace_, source_, percepts, now};
  if (!started_) {
    started_ = true;
    motivation_->start(context);
  }
  motivation_->tick(context);
}

}  // namespace mba
