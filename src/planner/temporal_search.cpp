#include "planner/temporal_search.hpp"

#include "planner/phase_registry.hpp"

namespace mba::planner {
namespace {

// The expansions each phase of the race to a first plan has in its first
// round; they double every round.
constexpr std::size_t kFirstRaceBudget = 1000;

}  // namespace

std::vector<PhaseSpec> one_agent_phases() {
  return {
      {"beam", 8},    {"beam", 16},   {"beam", 64},    {"first", 5},    {"beam", 256},
      {"beam", 1024}, {"beam", 4096}, {"beam", 16384}, {"complete", 1},
  };
}

std::vector<PhaseSpec> general_phases() {
  return {
      {"hill", 0},  {"greedy", 3}, {"concurrent", 3}, {"first", 5},   {"beam", 8},     {"beam", 16},
      {"beam", 64}, {"beam", 256}, {"beam", 1024},    {"beam", 4096}, {"beam", 16384}, {"complete", 1},
  };
}

TemporalSearch::TemporalSearch(const pddl::GroundTask& task, SearchOptions options) : search_(task, options) {
  std::vector<PhaseSpec> schedule = options.phases;
  if (schedule.empty()) schedule = search_.space().one_agent() ? one_agent_phases() : general_phases();
  PhaseRegistry standard;
  if (options.registry == nullptr) register_standard_phases(standard);
  const PhaseRegistry& registry = options.registry != nullptr ? *options.registry : standard;
  for (const PhaseSpec& spec : schedule) phases_.push_back(registry.make(spec));
}

// Until a first plan, the schedule's leading hill-climbing, greedy,
// concurrent and first-plan phases take turns, each with an expansion budget that doubles
// every round: one stuck on a plateau (greedy by actions on satellite with
// time windows) keeps the time from another that finds a plan at once (by
// makespan, there) for no longer than that one needs. Where one agent does
// everything, the schedule runs as written: its beams come first.
void TemporalSearch::race_to_a_first_plan(std::stop_token stop, SearchOutcome& out) {
  std::vector<SearchPhase*> lead;
  for (const auto& p : phases_) {
    if (!p->races_to_a_first_plan()) break;
    lead.push_back(p.get());
  }
  SearchBudget& budget = search_.budget();
  if (lead.size() < 2 || search_.space().one_agent()) return;
  // A phase that ran dry would again with more: the race goes on while
  // one of them was cut short.
  std::vector<char> dry(lead.size(), 0);
  // A phase cut off by its share returns without a word on the clock: ask it.
  for (std::size_t expansions = kFirstRaceBudget;
       !out.best && !out.exhausted && !budget.must_stop(stop, out) && !budget.out_of_budget(out); expansions *= 2) {
    bool cut_short = false;
    for (std::size_t i = 0; i < lead.size() && !out.best && !out.exhausted; ++i) {
      if (dry[i] != 0) continue;
      budget.give_phase(expansions, out);
      const PhaseEnd end = lead[i]->race(search_, stop, out);
      out.exhausted = end == PhaseEnd::Exhausted;
      if (end == PhaseEnd::RanDry) dry[i] = 1;
      cut_short = cut_short || end == PhaseEnd::Stopped;
      if (out.cancelled || out.timed_out) break;
    }
    if (!cut_short) break;
  }
  budget.share_what_is_left(1.0, out);
}

SearchOutcome TemporalSearch::run(std::stop_token stop) {
  search_.start_clock();
  SearchOutcome out;
  const SearchOptions& options = search_.options();
  const bool one_agent = search_.space().one_agent();
  const auto done = [&] { return out.cancelled || out.timed_out || (!options.anytime && out.best); };
  race_to_a_first_plan(stop, out);
  if (out.best && !one_agent && !out.cancelled) search_.compress(stop, out);
  for (std::size_t i = 0; i < phases_.size(); ++i) {
    if (done() || out.exhausted) break;
    const std::size_t plans_before = out.statistics.plans_found;
    out.exhausted = phases_[i]->run(search_, i + 1 == phases_.size(), stop, out);
    // A new plan is worth polishing before the next phase: a better one
    // bounds that phase more tightly. Where several agents act, its steps
    // move as early as they can first, even for a first plan only: that is
    // cheap beside the search, and makes the plan's steps overlap.
    const bool found = out.statistics.plans_found > plans_before && !out.cancelled;
    if (found && !one_agent) search_.compress(stop, out);
    if (options.anytime && options.polish && !out.exhausted && found) search_.polish(stop, out);
  }
  // Last, and for a first plan too: what the robot is sent to drive.
  if (out.best && one_agent && !out.cancelled) search_.skip_detours(stop, out);
  out.proven_optimal = out.exhausted && out.best.has_value() && search_.space().metric_monotone() &&
                       !search_.task().durations_at_bounds_only;
  out.statistics.total_seconds = search_.seconds_since_start();
  return out;
}

}  // namespace mba::planner
