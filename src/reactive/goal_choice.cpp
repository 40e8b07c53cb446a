#include "reactive/goal_choice.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>

namespace mba::reactive {
namespace {

constexpr ItemSet bit(std::size_t i) { return ItemSet{1} << i; }

double value_of(const std::vector<ChoiceItem>& items, ItemSet set) {
  double v = 0.0;
  for (std::size_t i = 0; i < items.size(); ++i)
    if ((set & bit(i)) != 0) v += items[i].value;
  return v;
}

double frees_at(const std::vector<ChoiceItem>& items, ItemSet set) {
  double end = 0.0;
  for (std::size_t i = 0; i < items.size(); ++i)
    if ((set & bit(i)) != 0) end = std::max(end, items[i].deadline);
  return end;
}

bool contains_any(const std::vector<ItemSet>& known, ItemSet set) {
  return std::ranges::any_of(known, [&](ItemSet k) { return (set & k) == k; });
}

// Exact: every set whose items fit pairwise, best first, until one fits whole.
GoalChoice choose_exactly(const std::vector<ChoiceItem>& items, const Feasible& feasible, GoalChoice out,
                          std::map<ItemSet, Fit> singles) {
  const std::size_t n = items.size();
  const ItemSet reachable = ~out.unreachable & (bit(n) - 1);
  std::map<int, int> group_size;
  for (const ChoiceItem& item : items)
    if (item.group >= 0) ++group_size[item.group];
  // compatible[i]: the items that fit with i in a plan of their own.
  std::vector<ItemSet> compatible(n, 0);
  std::vector<ItemSet> known_bad;
  std::map<ItemSet, Fit> known_fit = std::move(singles);
  for (std::size_t i = 0; i < n; ++i) {
    if ((reachable & bit(i)) == 0) continue;
    compatible[i] |= bit(i);
    for (std::size_t j = i + 1; j < n; ++j) {
      if ((reachable & bit(j)) == 0) continue;
      const ItemSet pair = bit(i) | bit(j);
      // Two of a larger group are never kept without the rest: the set decides.
      const bool same_group = items[i].group >= 0 && items[i].group == items[j].group;
      bool fits = true;
      if (!same_group || group_size[items[i].group] == 2) {
        ++out.checks;
        const auto r = feasible(pair);
        if (!r) {
          out.gave_up = true;
          return out;
        }
        fits = *r != Fit::No;
        known_fit[pair] = *r;
        if (!fits) known_bad.push_back(pair);
      }
      if (fits) {
        compatible[i] |= bit(j);
        compatible[j] |= bit(i);
      }
    }
  }
  std::vector<ItemSet> candidates;
  for (ItemSet set = reachable; set != 0; set = (set - 1) & reachable) {
    if (!respects_groups(items, set)) continue;
    bool pairwise = true;
    for (std::size_t i = 0; i < n && pairwise; ++i)
      if ((set & bit(i)) != 0 && (set & ~compatible[i]) != 0) pairwise = false;
    if (pairwise) candidates.push_back(set);
  }
  std::ranges::sort(candidates, [&](ItemSet a, ItemSet b) { return better_set(items, a, b); });
  // The first set that fits is of the greatest value and items; one that
  // fits only at the top speed gives way to a later one as good that fits
  // at the average speed.
  std::optional<ItemSet> tight;
  for (const ItemSet set : candidates) {
    if (tight && (std::popcount(set) != std::popcount(*tight) ||
                  std::abs(value_of(items, set) - value_of(items, *tight)) > 1e-9))
      break;
    if (contains_any(known_bad, set)) continue;
    Fit fit = Fit::No;
    if (const auto known = known_fit.find(set); known != known_fit.end()) {
      fit = known->second;
    } else {
      ++out.checks;
      const auto r = feasible(set);
      if (!r) {
        out.gave_up = true;
        return out;
      }
      fit = *r;
    }
    if (fit == Fit::No) {
      known_bad.push_back(set);
      continue;
    }
    if (fit == Fit::Yes) {
      out.keep = set;
      return out;
    }
    if (!tight) tight = set;
  }
  if (tight) out.keep = *tight;
  return out;
}

// Greedy: the most valuable first, each kept when a plan still meets all kept.
GoalChoice choose_greedily(const std::vector<ChoiceItem>& items, const Feasible& feasible, GoalChoice out) {
  out.exact = false;
  std::vector<std::size_t> order(items.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::ranges::stable_sort(order, [&](std::size_t a, std::size_t b) {
    if (items[a].value != items[b].value) return items[a].value > items[b].value;
    return items[a].deadline < items[b].deadline;
  });
  for (const std::size_t i : order) {
    if ((out.unreachable & bit(i)) != 0) continue;
    const ItemSet set = out.keep | bit(i);
    if (!respects_groups(items, set)) continue;
    ++out.checks;
    const auto r = feasible(set);
    if (!r) {
      out.gave_up = true;
      return out;
    }
    if (*r != Fit::No) out.keep = set;
  }
  return out;
}

}  // namespace

bool respects_groups(const std::vector<ChoiceItem>& items, ItemSet set) {
  std::map<int, std::pair<int, int>> groups;  // in the set, in all
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (items[i].group < 0) continue;
    auto& [in, all] = groups[items[i].group];
    ++all;
    if ((set & bit(i)) != 0) ++in;
  }
  return std::ranges::all_of(groups,
                             [](const auto& g) { return g.second.first <= 1 || g.second.first == g.second.second; });
}

bool better_set(const std::vector<ChoiceItem>& items, ItemSet a, ItemSet b) {
  constexpr double kSame = 1e-9;
  const double va = value_of(items, a);
  const double vb = value_of(items, b);
  if (std::abs(va - vb) > kSame) return va > vb;
  if (std::popcount(a) != std::popcount(b)) return std::popcount(a) > std::popcount(b);
  const double fa = frees_at(items, a);
  const double fb = frees_at(items, b);
  if (std::abs(fa - fb) > kSame) return fa < fb;
  // Requested first: the set that holds the lowest item where they differ.
  const ItemSet differ = a ^ b;
  return differ != 0 && (a & (differ & (~differ + 1))) != 0;
}

GoalChoice choose_goals(const std::vector<ChoiceItem>& items, const Feasible& feasible, std::size_t exact_up_to) {
  GoalChoice out;
  if (items.size() > 64) throw std::invalid_argument("choose_goals: more than 64 goals with a deadline");
  std::map<ItemSet, Fit> singles;
  for (std::size_t i = 0; i < items.size(); ++i) {
    ++out.checks;
    const auto r = feasible(bit(i));
    if (!r) {
      out.gave_up = true;
      return out;
    }
    singles[bit(i)] = *r;
    if (*r == Fit::No) out.unreachable |= bit(i);
  }
  constexpr std::size_t kLargestExact = 20;  // 2^20 sets to order
  if (items.size() > std::min(exact_up_to, kLargestExact)) return choose_greedily(items, feasible, out);
  return choose_exactly(items, feasible, out, std::move(singles));
}

}  // namespace mba::reactive
