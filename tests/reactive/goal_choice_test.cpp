#include "reactive/goal_choice.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <functional>
#include <random>

namespace mba::reactive {
namespace {

constexpr ItemSet bit(std::size_t i) { return ItemSet{1} << i; }

// Feasibility as a planner would answer it: a set fits unless it holds one
// of the minimal clashes, and only at the top speed when it holds one of
// the tight ones (both monotone, as the choice assumes).
struct Clashes {
  std::vector<ItemSet> minimal;
  std::vector<ItemSet> tight;
  int asked = 0;
  std::optional<Fit> operator()(ItemSet set) {
    ++asked;
    for (const ItemSet c : minimal)
      if ((set & c) == c) return Fit::No;
    for (const ItemSet c : tight)
      if ((set & c) == c) return Fit::OnlyAtTopSpeed;
    return Fit::Yes;
  }
};

bool fits(Clashes c, ItemSet set) { return *c(set) != Fit::No; }

// The best set by brute force: of every set that respects the groups and
// fits, the greatest value and items; among those, one that fits at the
// average speed if any; then by better_set.
ItemSet best_by_brute_force(const std::vector<ChoiceItem>& items, Clashes clashes) {
  const auto rank = [&](ItemSet set) {
    double v = 0.0;
    for (std::size_t i = 0; i < items.size(); ++i)
      if ((set & bit(i)) != 0) v += items[i].value;
    return std::pair{v, std::popcount(set)};
  };
  ItemSet best = 0;
  bool any = false;
  for (ItemSet set = 1; set < bit(items.size()); ++set) {
    if (!respects_groups(items, set) || !fits(clashes, set)) continue;
    if (!any) {
      best = set;
      any = true;
      continue;
    }
    const auto rs = rank(set);
    const auto rb = rank(best);
    if (std::abs(rs.first - rb.first) > 1e-9 || rs.second != rb.second) {
      if (rs.first > rb.first + 1e-9 || (std::abs(rs.first - rb.first) <= 1e-9 && rs.second > rb.second)) best = set;
      continue;
    }
    const bool easy_set = *clashes(set) == Fit::Yes;
    const bool easy_best = *clashes(best) == Fit::Yes;
    if (easy_set != easy_best) {
      if (easy_set) best = set;
      continue;
    }
    if (better_set(items, set, best)) best = set;
  }
  return best;
}

struct RandomCase {
  std::vector<ChoiceItem> items;
  Clashes clashes;
};

RandomCase random_case(std::mt19937_64& rng, std::size_t n) {
  RandomCase c;
  std::uniform_int_distribution<int> priority(1, 3);
  std::uniform_int_distribution<int> deadline(100, 900);
  std::uniform_int_distribution<int> coin(0, 5);
  int group = -1;
  for (std::size_t i = 0; i < n; ++i) {
    ChoiceItem item{static_cast<double>(priority(rng) * 10), static_cast<double>(deadline(rng)), -1};
    // Now and then a member of the group the item before is in (or a new one).
    if (i > 0 && coin(rng) == 0) {
      if (c.items.back().group < 0) c.items.back().group = ++group;
      item.group = c.items.back().group;
    }
    c.items.push_back(item);
  }
  std::uniform_int_distribution<std::size_t> pick(0, n - 1);
  std::uniform_int_distribution<std::size_t> how_many(0, 2 * n);
  std::uniform_int_distribution<int> size(1, 3);
  for (std::size_t k = how_many(rng); k-- > 0;) {
    ItemSet clash = 0;
    for (int s = size(rng); s-- > 0;) clash |= bit(pick(rng));
    // Clashes of one item alone are rarer than between several; a third
    // are tight rather than impossible.
    if (std::popcount(clash) == 1 && coin(rng) != 0) continue;
    (coin(rng) < 2 ? c.clashes.tight : c.clashes.minimal).push_back(clash);
  }
  return c;
}

TEST(GoalChoice, IsExactOnEverySmallSet) {
  std::mt19937_64 rng(20261219);
  int cases = 0;
  int with_a_choice = 0;
  for (std::size_t n = 1; n <= 8; ++n) {
    for (int round = 0; round < 150; ++round) {
      RandomCase c = random_case(rng, n);
      const ItemSet expected = best_by_brute_force(c.items, c.clashes);
      const GoalChoice choice = choose_goals(c.items, std::ref(c.clashes));
      ASSERT_EQ(choice.keep, expected) << "n " << n << " round " << round;
      EXPECT_TRUE(choice.exact);
      EXPECT_FALSE(choice.gave_up);
      EXPECT_EQ(choice.checks, c.clashes.asked);
      // Unreachable: exactly the items that clash alone.
      for (std::size_t i = 0; i < n; ++i) EXPECT_EQ((choice.unreachable & bit(i)) != 0, !fits(c.clashes, bit(i)));
      ++cases;
      if (expected != bit(n) - 1) ++with_a_choice;
    }
  }
  EXPECT_EQ(cases, 8 * 150);
  EXPECT_GT(with_a_choice, 600) << "most cases must leave something out, or nothing is tested";
}

TEST(GoalChoice, PrefersTheGreatestValueThenTheMostGoalsThenTheEarliestEnd) {
  // 0 (value 30) clashes with 1 and 2 (10 each), which fit together: 30 beats 20.
  Clashes c{{bit(0) | bit(1), bit(0) | bit(2)}};
  EXPECT_EQ(choose_goals({{30, 500}, {10, 300}, {10, 400}}, c).keep, bit(0));
  // Equal values: two goals beat one.
  EXPECT_EQ(choose_goals({{20, 500}, {10, 300}, {10, 400}}, c).keep, bit(1) | bit(2));
  // Equal value and count: the set that ends first.
  Clashes pair{{bit(0) | bit(1)}};
  EXPECT_EQ(choose_goals({{10, 500}, {10, 300}}, pair).keep, bit(1));
  // All equal: the one requested first.
  EXPECT_EQ(choose_goals({{10, 300}, {10, 300}}, pair).keep, bit(0));
}

TEST(GoalChoice, OneThatFitsAtTheAverageSpeedBeatsOneAsGoodThatNeedsTheTopSpeed) {
  // {0, 2} and {1, 2} are worth as much; {0, 2} ends first but holds only
  // if the robot keeps to its top speed.
  Clashes c{{bit(0) | bit(1)}, {bit(0) | bit(2)}};
  EXPECT_EQ(choose_goals({{10, 300}, {10, 400}, {10, 500}}, std::ref(c)).keep, bit(1) | bit(2));
  // Still, more value beats more room.
  Clashes worth{{bit(0) | bit(1)}, {bit(0) | bit(2)}};
  EXPECT_EQ(choose_goals({{30, 300}, {10, 400}, {10, 500}}, std::ref(worth)).keep, bit(0) | bit(2));
}

TEST(GoalChoice, AGroupIsKeptWholeOrOneMemberAlone) {
  // 0 and 1 are one group (one stay over both periods); the whole clashes
  // with 2 (worth more than either member), member 1 alone does not.
  const std::vector<ChoiceItem> items{{10, 400, 0}, {10, 500, 0}, {15, 300}};
  Clashes c{{bit(0) | bit(1) | bit(2), bit(0) | bit(2)}};
  EXPECT_EQ(choose_goals(items, c).keep, bit(1) | bit(2));
  Clashes none{};
  EXPECT_EQ(choose_goals(items, none).keep, bit(0) | bit(1) | bit(2));
  // Two of a group of three are never kept without the third.
  const std::vector<ChoiceItem> three{{10, 400, 0}, {10, 500, 0}, {10, 600, 0}};
  EXPECT_FALSE(respects_groups(three, bit(0) | bit(1)));
  EXPECT_TRUE(respects_groups(three, bit(2)));
  EXPECT_TRUE(respects_groups(three, bit(0) | bit(1) | bit(2)));
}

TEST(GoalChoice, PastTheExactLimitAGreedyChoiceThatStillFits) {
  std::mt19937_64 rng(7);
  for (int round = 0; round < 50; ++round) {
    RandomCase c = random_case(rng, 14);
    const GoalChoice choice = choose_goals(c.items, c.clashes, 10);
    EXPECT_FALSE(choice.exact);
    EXPECT_TRUE(fits(c.clashes, choice.keep) || choice.keep == 0);
    EXPECT_LE(choice.checks, 28) << "one check per item alone, one per item added";
  }
}

TEST(GoalChoice, GivesUpWhenThePlannerCannotAnswer) {
  int asked = 0;
  const GoalChoice choice = choose_goals({{10, 100}, {10, 200}}, [&](ItemSet) -> std::optional<Fit> {
    return ++asked < 2 ? std::optional<Fit>{Fit::Yes} : std::nullopt;
  });
  EXPECT_TRUE(choice.gave_up);
  EXPECT_EQ(choice.keep, 0U);
}

}  // namespace
}  // namespace mba::reactive
