#include "planner/planner.hpp"

namespace mba::planner {

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::Solved: return "solved";
    case PlanStatus::SolvedOptimal: return "solved optimally";
    case PlanStatus::Unsolvable: return "unsolvable";
    case PlanStatus::NoPlanInTime: return "no plan in time";
    case PlanStatus::Cancelled: return "cancelled";
    case PlanStatus::Failed: return "failed";
  }
  return "?";
}

}  // namespace mba::planner
