#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/motivation.hpp"
#include "motivations/requests.hpp"

namespace mba {

// Obey (instinctual): takes the user's requests at their times — a Guard or
// a Deliver-Message becomes a high-level task it recommends; a cancellation
// cancels the task of an earlier request.
class Obey final : public Motivation {
 public:
  explicit Obey(std::vector<UserRequest> requests, Duration period = std::chrono::milliseconds(100));
  SourceKind kind() const override { return SourceKind::Instinctual; }
  Duration period() const override { return period_; }
  void tick(MotivationContext& context) override;

  // The task made for each request id so far.
  [[nodiscard]] const std::map<std::string, TaskId>& tasks_by_request() const { return tasks_; }

 private:
  std::vector<UserRequest> requests_;  // in time order
  Duration period_;
  std::size_t next_ = 0;
  std::map<std::string, TaskId> tasks_;
};

}  // namespace mba
