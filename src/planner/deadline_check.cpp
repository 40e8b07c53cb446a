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

namespace {

// How long the intervals are open between `from` and `to`.
double open_between(std::span<const OpenInterval> intervals, double from, double to) {
  double total = 0.0;
  for (const auto& i : intervals) {
    const double a = std::max(i.open, from);
    const double b = std::min(i.close, to);
    if (b > a) total += b - a;
  }
  return total;
}

}  // namespace

bool work_fits_in_windows(std::vector<ResourceJob> jobs, std::span<const std::vector<OpenInterval>> open) {
  constexpr double kSlack = 1e-6;
  std::ranges::sort(jobs, {}, &ResourceJob::deadline);
  std::vector<double> releases;
  releases.reserve(jobs.size());
  for (const auto& j : jobs) releases.push_back(j.release);
  std::ranges::sort(releases);
  releases.erase(std::unique(releases.begin(), releases.end()), releases.end());
  for (const double from : releases) {
    double work = 0.0;
    std::uint64_t resources = 0;
    for (std::size_t k = 0; k < jobs.size(); ++k) {
      if (jobs[k].release < from) continue;
      work += jobs[k].duration;
      resources |= jobs[k].resources;
      // The jobs so far are all those released from `from` and due by this deadline.
      double capacity = 0.0;
      for (std::size_t r = 0; r < open.size() && r < 64; ++r)
        if ((resources >> r) & 1U) capacity += open_between(open[r], from, jobs[k].deadline);
      if (work > capacity + kSlack) return false;
    }
  }
  return true;
}

}  // namespace mba::planner
