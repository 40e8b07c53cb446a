#include "planner/window_tour.hpp"

#include <algorithm>
#include <vector>

namespace mba::planner {

double earliest_tour_end(const LocationGraph& graph, int place, double start, std::span<const TourJob> jobs,
                         const WindowFit& fit) {
  const std::size_t n = jobs.size();
  if (n == 0) return start;
  const std::size_t subsets = std::size_t{1} << n;
  // done[mask * n + last]: the earliest time the jobs in mask are done, the last one being `last`.
  std::vector<double> done(subsets * n, kUnreachable);
  const auto visit = [&](std::size_t job, int from, double free) {
    const double arrival = free + graph.travel(from, jobs[job].place);
    if (arrival == kUnreachable) return kUnreachable;
    const double begin = fit(jobs[job].action, arrival, jobs[job].duration);
    return begin == kUnreachable ? kUnreachable : begin + jobs[job].duration;
  };
  for (std::size_t j = 0; j < n; ++j) done[(std::size_t{1} << j) * n + j] = visit(j, place, start);
  for (std::size_t mask = 1; mask < subsets; ++mask)
    for (std::size_t last = 0; last < n; ++last) {
      const double t = done[mask * n + last];
      if (t == kUnreachable) continue;
      for (std::size_t next = 0; next < n; ++next) {
        if ((mask >> next) & 1U) continue;
        const std::size_t to = (mask | (std::size_t{1} << next)) * n + next;
        done[to] = std::min(done[to], visit(next, jobs[last].place, t));
      }
    }
  return *std::min_element(done.begin() + static_cast<std::ptrdiff_t>((subsets - 1) * n), done.end());
}

}  // namespace mba::planner
