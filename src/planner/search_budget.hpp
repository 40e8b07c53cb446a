#pragma once

#include <chrono>
#include <cstddef>
#include <stop_token>

#include "planner/search_options.hpp"

namespace mba::planner {

// What a search may spend, and what the phase under way has of it: the
// whole search's deadline and expansions (SearchOptions), and a share of
// what is left, so that one phase that cannot find a plan leaves time to
// the next.
class SearchBudget {
 public:
  using Clock = std::chrono::steady_clock;
  SearchBudget(Clock::time_point deadline, std::size_t max_expansions)
      : deadline_(deadline), max_expansions_(max_expansions) {}

  // Cancelled, or past the deadline: says which in `out`.
  bool must_stop(std::stop_token stop, SearchOutcome& out) const;
  // The expansions are spent (that counts as the deadline in `out`).
  bool out_of_budget(SearchOutcome& out) const;
  // The phase under way may use `fraction` of the time and expansions left, from now.
  void share_what_is_left(double fraction, const SearchOutcome& out);
  // The phase under way may expand `expansions` more states, until the search's deadline.
  void give_phase(std::size_t expansions, const SearchOutcome& out);
  [[nodiscard]] bool past_phase_share(const SearchOutcome& out) const;

  [[nodiscard]] Clock::time_point deadline() const { return deadline_; }
  [[nodiscard]] std::size_t max_expansions() const { return max_expansions_; }  // 0: none

 private:
  Clock::time_point deadline_;
  std::size_t max_expansions_;
  Clock::time_point phase_deadline_ = Clock::time_point::max();
  std::size_t phase_expansions_ = 0;  // 0: no share of expansions
};

}  // namespace mba::planner
