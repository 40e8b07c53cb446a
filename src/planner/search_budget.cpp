#include "planner/search_budget.hpp"

#include <algorithm>

namespace mba::planner {

bool SearchBudget::must_stop(std::stop_token stop, SearchOutcome& out) const {
  if (stop.stop_requested())
    out.cancelled = true;
  else if (Clock::now() >= deadline_)
    out.timed_out = true;
  return out.cancelled || out.timed_out;
}

bool SearchBudget::out_of_budget(SearchOutcome& out) const {
  const bool spent = max_expansions_ > 0 && out.statistics.expanded >= max_expansions_;
  if (spent) out.timed_out = true;
  return spent;
}

void SearchBudget::share_what_is_left(double fraction, const SearchOutcome& out) {
  const auto now = Clock::now();
  phase_deadline_ = deadline_ == Clock::time_point::max()
                        ? Clock::time_point::max()
                        : now + std::chrono::duration_cast<Clock::duration>((deadline_ - now) * fraction);
  phase_expansions_ =
      max_expansions_ == 0
          ? 0
          : out.statistics.expanded +
                static_cast<std::size_t>(fraction * static_cast<double>(max_expansions_ - out.statistics.expanded));
}

void SearchBudget::give_phase(std::size_t expansions, const SearchOutcome& out) {
  phase_deadline_ = deadline_;
  phase_expansions_ = out.statistics.expanded + expansions;
  if (max_expansions_ > 0) phase_expansions_ = std::min(phase_expansions_, max_expansions_);
}

bool SearchBudget::past_phase_share(const SearchOutcome& out) const {
  return (phase_expansions_ > 0 && out.statistics.expanded >= phase_expansions_) || Clock::now() >= phase_deadline_;
}

}  // namespace mba::planner
