#include "core/arbitration.hpp"

#include <algorithm>
#include <stdexcept>

namespace mba {

SubsumptionArbiter::SubsumptionArbiter(std::vector<std::string> priority) : priority_(std::move(priority)) {}

std::size_t SubsumptionArbiter::rank_of(std::string_view behavior) const {
  const auto it = std::find(priority_.begin(), priority_.end(), behavior);
  return static_cast<std::size_t>(it - priority_.begin());  // unlisted: priority_.size()
}

ArbitrationResult SubsumptionArbiter::arbitrate(std::span<const BehaviorProposal> proposals) const {
  ArbitrationResult result;
  std::optional<std::size_t> winner;
  std::size_t best_rank = 0;
  for (std::size_t i = 0; i < proposals.size(); ++i) {
    if (!proposals[i].command) continue;
    const std::size_t rank = rank_of(proposals[i].behavior);
    if (!winner || rank < best_rank) {
      winner = i;
      best_rank = rank;
    }
  }
  if (winner) {
    result.command = *proposals[*winner].command;
    result.exploited.push_back(*winner);
  }
  return result;
}

FusionArbiter::FusionArbiter(std::map<std::string, double, std::less<>> weights, double default_weight)
    : weights_(std::move(weights)), default_weight_(default_weight) {
  const auto negative = [](double w) { return w < 0.0; };
  if (negative(default_weight_) ||
      std::any_of(weights_.begin(), weights_.end(), [&](const auto& kv) { return negative(kv.second); })) {
    throw std::invalid_argument("FusionArbiter: weights must not be negative");
  }
}

ArbitrationResult FusionArbiter::arbitrate(std::span<const BehaviorProposal> proposals) const {
  ArbitrationResult result;
  double total = 0.0;
  for (std::size_t i = 0; i < proposals.size(); ++i) {
    if (!proposals[i].command) continue;
    const auto it = weights_.find(proposals[i].behavior);
    const double w = it == weights_.end() ? default_weight_ : it->second;
    if (w <= 0.0) continue;
    result.command.linear += w * proposals[i].command->linear;
    result.command.angular += w * proposals[i].command->angular;
    total += w;
    result.exploited.push_back(i);
  }
  if (total > 0.0) {
    result.command.linear /= total;
    result.command.angular /= total;
  }
  return result;
}

}  // namespace mba
