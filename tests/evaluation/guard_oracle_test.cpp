#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "evaluation/guard_oracle.hpp"

namespace mba::evaluation {
namespace {

// Three places: A-B 30 m, B-C 20 m, A-C 50 m, and D that nothing reaches.
// At 0.5 m/s that is 60 s from A to B, 40 s from B to C, 100 s from A to C.
std::optional<double> metres(const std::string& a, const std::string& b) {
  if (a == b) return 0.0;
  if (a == "D" || b == "D") return std::nullopt;
  const std::map<std::string, double> d{{"AB", 30.0}, {"BA", 30.0}, {"BC", 20.0},
                                        {"CB", 20.0}, {"AC", 50.0}, {"CA", 50.0}};
  return d.at(a + b);
}

constexpr double kSpeed = 0.5;

GuardBound bound(const std::vector<OracleGuard>& guards) { return guards_upper_bound(guards, metres, kSpeed); }

TEST(GuardOracle, NoGuardsNoneKept) { EXPECT_EQ(bound({}).keepable, 0); }

TEST(GuardOracle, AGuardRequestedByItsStartCanBeKeptFromAnywhere) {
  // Requested the second it starts: the bound assumes nothing of where the
  // robot is, so it may already be there.
  EXPECT_EQ(bound({{"g", "A", 100, 100, 60}}).keepable, 1);
}

TEST(GuardOracle, AGuardRequestedAfterItsStartCannot) { EXPECT_EQ(bound({{"g", "A", 101, 100, 60}}).keepable, 0); }

TEST(GuardOracle, AChainThatFitsExactly) {
  // g1 at A ends at 200; A to B takes 60 s; g2 at B starts at 260.
  const auto b = bound({{"g1", "A", 0, 100, 100}, {"g2", "B", 0, 260, 50}});
  EXPECT_EQ(b.keepable, 2);
  EXPECT_THAT(b.chain, ::testing::ElementsAre("g1", "g2"));
}

TEST(GuardOracle, AClashByTravel) {
  // One second short: 200 + 60 > 259.
  EXPECT_EQ(bound({{"g1", "A", 0, 100, 100}, {"g2", "B", 0, 259, 50}}).keepable, 1);
}

TEST(GuardOracle, AClashByOverlap) {
  // At A over [100, 200] and at B over [150, 250]: one of the two.
  const auto b = bound({{"g1", "A", 0, 100, 100}, {"g2", "B", 0, 150, 100}});
  EXPECT_EQ(b.keepable, 1);
  EXPECT_THAT(b.chain, ::testing::ElementsAre("g1"));
}

TEST(GuardOracle, TwoGuardsAtTheSameAreaWhosePeriodsOverlapAreBothKept) {
  // A over [100, 200] and [150, 300]: stay at A from 100 to 300. Then B at
  // 330 is too soon (300 + 60 > 330), at 360 just in time.
  EXPECT_EQ(bound({{"g1", "A", 0, 100, 100}, {"g2", "A", 0, 150, 150}}).keepable, 2);
  EXPECT_EQ(bound({{"g1", "A", 0, 100, 100}, {"g2", "A", 0, 150, 150}, {"g3", "B", 0, 330, 60}}).keepable, 2);
  const auto all = bound({{"g1", "A", 0, 100, 100}, {"g2", "A", 0, 150, 150}, {"g3", "B", 0, 360, 60}});
  EXPECT_EQ(all.keepable, 3);
  EXPECT_THAT(all.chain, ::testing::ElementsAre("g1", "g2", "g3"));
}

TEST(GuardOracle, AGuardInsideAnotherAtTheSameAreaHoldsTheRobotTillTheLongerEnds) {
  // g1 at A over [100, 400] holds the robot there till 400: with g2 at A
  // over [150, 200], g3 at B from 270 can follow g2 (200 + 60 <= 270) but
  // not g1. Two at most, not three.
  const auto b = bound({{"g1", "A", 0, 100, 300}, {"g2", "A", 0, 150, 50}, {"g3", "B", 0, 270, 60}});
  EXPECT_EQ(b.keepable, 2);
}

TEST(GuardOracle, ALateRequestIsPursuedOnlyOnceMade) {
  // g2 at B from 300, requested at 250: the robot leaves A at max(200, 250)
  // and is at B at 310, too late; requested at 240 it is there at 300.
  EXPECT_EQ(bound({{"g1", "A", 0, 100, 100}, {"g2", "B", 250, 300, 60}}).keepable, 1);
  EXPECT_EQ(bound({{"g1", "A", 0, 100, 100}, {"g2", "B", 240, 300, 60}}).keepable, 2);
}

TEST(GuardOracle, TheBestChainSkipsAGuardThatBlocksTwo) {
  // g1 at C over [100, 500] overlaps both g2 (A, [150, 200]) and g3 (B,
  // [300, 350]), which can be kept together (200 + 60 <= 300).
  const auto b = bound({{"g1", "C", 0, 100, 400}, {"g2", "A", 0, 150, 50}, {"g3", "B", 0, 300, 50}});
  EXPECT_EQ(b.keepable, 2);
  EXPECT_THAT(b.chain, ::testing::ElementsAre("g2", "g3"));
}

TEST(GuardOracle, NoChainThroughAPlaceNothingReaches) {
  EXPECT_EQ(bound({{"g1", "A", 0, 100, 100}, {"g2", "D", 0, 1000, 60}}).keepable, 1);
}

TEST(DeliveriesBound, RequestPlusTripPlusTwoMessagesTheLatest) {
  // d1: 10 + 60 + 2 x 5 = 80; d2: 100 + 40 + 10 = 150.
  EXPECT_DOUBLE_EQ(deliveries_lower_bound_s({{"d1", "A", "B", 10}, {"d2", "B", "C", 100}}, metres, kSpeed), 150.0);
  EXPECT_DOUBLE_EQ(deliveries_lower_bound_s({}, metres, kSpeed), 0.0);
  EXPECT_TRUE(std::isinf(deliveries_lower_bound_s({{"d1", "A", "D", 0}}, metres, kSpeed)));
}

TEST(OracleTasks, LeavesOutWhatALaterRequestCancels) {
  const std::vector<UserRequest> requests{
      {at_seconds(0), "g1", guard_request("A", at_seconds(100), seconds(50))},
      {at_seconds(0), "g2", guard_request("B", at_seconds(300), seconds(50))},
      {at_seconds(5), "m1", delivery_request("A", "B")},
      {at_seconds(6), "m2", delivery_request("B", "C")},
      {at_seconds(120), "c1", CancelRequest{"g1"}},  // during g1: it is out
      {at_seconds(400), "c2", CancelRequest{"g2"}},  // after g2 ended: it counts
      {at_seconds(500), "c3", CancelRequest{"m1"}},
  };
  const OracleTasks tasks = oracle_tasks(requests);
  ASSERT_EQ(tasks.guards.size(), 1U);
  EXPECT_EQ(tasks.guards[0].id, "g2");
  EXPECT_DOUBLE_EQ(tasks.guards[0].end_s(), 350.0);
  ASSERT_EQ(tasks.deliveries.size(), 1U);
  EXPECT_EQ(tasks.deliveries[0].id, "m2");
  EXPECT_DOUBLE_EQ(tasks.deliveries[0].requested_s, 6.0);
}

}  // namespace
}  // namespace mba::evaluation
