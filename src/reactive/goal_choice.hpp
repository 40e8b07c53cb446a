#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace mba::reactive {

// One goal with a deadline, as the choice of what to keep sees it.
struct ChoiceItem {
  double value = 1.0;     // its priority
  double deadline = 0.0;  // when its window closes (mission seconds)
  // Items of one group (Guards at one place whose periods overlap) are
  // kept all together, by one stay, or at most one of them alone; -1: none.
  int group = -1;
};

// A set of items as a bit mask (bit i: item i); at most 64 items.
using ItemSet = std::uint64_t;

// Whether one plan meets every item of a set: no, only if the robot keeps to
// its top speed all along (a plan with no room for a slower leg), or yes.
enum class Fit : std::uint8_t { No, OnlyAtTopSpeed, Yes };

// Nothing when the planner could not answer (it failed or was stopped):
// the choice gives up then.
using Feasible = std::function<std::optional<Fit>(ItemSet)>;

struct GoalChoice {
  ItemSet keep = 0;
  // Items no plan meets even alone: they can no longer be met.
  ItemSet unreachable = 0;
  bool exact = true;     // false past `exact_up_to` items: a greedy choice
  bool gave_up = false;  // the planner could not answer
  int checks = 0;        // calls of `feasible`
};

// Which items to keep, as an optimisation: a feasible set of the greatest
// value (sum of priorities); among those of equal value the one with the
// most items, then one that fits at the average speed over one that fits
// only at the top speed (the robot seldom keeps to it), then the one whose
// last deadline comes first (as in interval scheduling, it frees the robot
// soonest and so leaves the most room for what is requested next), then
// the one whose items were requested first (lower indices). Feasibility is taken to be monotone (what a plan meets,
// a plan meets without one goal more), so each item is checked alone, then
// each pair, and the sets are tried best first among those whose pairs
// all fit: exact up to `exact_up_to` items (at most 2^n sets ordered, and
// n + n(n-1)/2 + a few checks); beyond, items are added greedily, most
// valuable and earliest deadline first (n checks).
[[nodiscard]] GoalChoice choose_goals(const std::vector<ChoiceItem>& items, const Feasible& feasible,
                                      std::size_t exact_up_to = 10);

// Whether a set respects the groups: all of a group's items or at most one.
[[nodiscard]] bool respects_groups(const std::vector<ChoiceItem>& items, ItemSet set);

// The order of preference between two sets as choose_goals uses it, but
// for how they fit: value, items, last deadline, requested first.
[[nodiscard]] bool better_set(const std::vector<ChoiceItem>& items, ItemSet a, ItemSet b);

}  // namespace mba::reactive
