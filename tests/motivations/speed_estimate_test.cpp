#include "motivations/speed_estimate.hpp"

#include <gtest/gtest.h>

namespace mba {
namespace {

TEST(SpeedEstimate, NothingUntilTwentyMetresAreMeasured) {
  SpeedEstimate s;
  s.moving("(goto r p1 p2)@0", 0.0, 15.0);
  s.arrived(30.0);
  EXPECT_FALSE(s.speed().has_value());
  s.moving("(goto r p2 p3)@30", 30.0, 10.0);
  s.arrived(50.0);
  ASSERT_TRUE(s.speed().has_value());
  EXPECT_DOUBLE_EQ(*s.speed(), 25.0 / 50.0);
}

TEST(SpeedEstimate, AMoveReplannedIsMeasuredFromItsNewStart) {
  SpeedEstimate s;
  s.moving("(goto r p1 p2)@0", 0.0, 40.0);
  s.moving("(goto r p1 p2)@0", 5.0, 40.0);  // the same move, seen again: still from 0
  s.moving("(goto r here p2)@10", 10.0, 30.0);
  s.arrived(70.0);
  ASSERT_TRUE(s.speed().has_value());
  EXPECT_DOUBLE_EQ(*s.speed(), 0.5);
}

TEST(SpeedEstimate, ShortLegsAndArrivalsWithoutAMoveTellNothing) {
  SpeedEstimate s;
  s.arrived(3.0);
  s.moving("(goto r p1 p2)@0", 0.0, 2.0);
  s.arrived(100.0);
  EXPECT_DOUBLE_EQ(s.metres_measured(), 0.0);
  s.moving("(goto r p2 p3)@100", 100.0, 30.0);
  s.arrived(160.0);
  s.arrived(500.0);  // no move under way: nothing added
  EXPECT_DOUBLE_EQ(*s.speed(), 0.5);
}

}  // namespace
}  // namespace mba
