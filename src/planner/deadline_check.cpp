#include "planner/deadline_check.hpp"

#include <algorithm>
#include <functional>
#include <queue>

namespace mba::planner {

bool deadlines_can_be_met(std::vector<DeadlineJob> jobs, double available) {
  constexpr double kSlack = 1e-6;
  std::ranges::sort(jobs, {}, &DeadlineJob::release);
  // (deadline, work left) of the released jobs, earliest deadline on top.
  std::priority_queue<std::pair<double, double>, std::vector<std::pair<double, double>>, std::greater<>> ready;
  double now = available;
  std::size_t next = 0;
  while (next < jobs.size() || !ready.empty()) {
    if (ready.empty()) now = std::max(now, jobs[next].release);
    while (next < jobs.size() && jobs[next].release <= now) {
      ready.emplace(jobs[next].deadline, jobs[next].duration);
      ++next;
    }
    auto [deadline, left] = ready.top();
    ready.pop();
    // Work on the most urgent job until it is done or the next job arrives.
    const double until = next < jobs.size() ? std::min(now + left, jobs[next].release) : now + left;
    left -= until - now;
    now = until;
    if (left > kSlack) {
      ready.emplace(deadline, left);
    } else if (now > deadline + kSlack) {
      return false;
    }
  }
  return true;
}

}  // namespace mba::planner
