#pragma once

#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/percepts.hpp"

namespace mba {

// What one active behavior offers the actuators this cycle.
struct BehaviorProposal {
  std::string_view behavior;
  std::optional<MotorCommand> command;
};

struct ArbitrationResult {
  MotorCommand command;                // a stop when no proposal has a command
  std::vector<std::size_t> exploited;  // indices of the proposals whose command reached the actuators
};

// Chooses what reaches the actuators among the active behaviors' proposals.
class Arbiter {
 public:
  virtual ~Arbiter() = default;
  [[nodiscard]] virtual ArbitrationResult arbitrate(std::span<const BehaviorProposal> proposals) const = 0;
};

// Subsumption: the highest-priority behavior with a command wins alone.
// `priority` lists behaviors highest first; any behavior missing from it
// ranks below all listed ones, in proposal order.
class SubsumptionArbiter final : public Arbiter {
 public:
  explicit SubsumptionArbiter(std::vector<std::string> priority);
  [[nodiscard]] ArbitrationResult arbitrate(std::span<const BehaviorProposal> proposals) const override;

 private:
  [[nodiscard]] std::size_t rank_of(std::string_view behavior) const;
  std::vector<std::string> priority_;
};

// Motor-schema fusion: the weighted mean of every command offered; each
// behavior with a positive weight that offered one is exploited.
class FusionArbiter final : public Arbiter {
 public:
  explicit FusionArbiter(std::map<std::string, double, std::less<>> weights, double default_weight = 1.0);
  [[nodiscard]] ArbitrationResult arbitrate(std::span<const BehaviorProposal> proposals) const override;

 private:
  std::map<std::string, double, std::less<>> weights_;
  double default_weight_;
};

}  // namespace mba
