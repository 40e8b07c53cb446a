#include <gtest/gtest.h>

#include "core/clock.hpp"
#include "core/sources.hpp"

namespace mba {
namespace {

TEST(SourceRegistry, NumbersSourcesInOrderAndFindsThemByName) {
  SourceRegistry sources;
  const SourceId s = sources.add({"Survive", "S", SourceKind::Instinctual});
  const SourceId p = sources.add({"Plan", "P", SourceKind::Rational});
  EXPECT_EQ(s.index, 0);
  EXPECT_EQ(p.index, 1);
  EXPECT_EQ(sources.find("Plan"), p);
  EXPECT_EQ(sources.find("Nobody"), std::nullopt);
  EXPECT_EQ(sources.info(p).kind, SourceKind::Rational);
  EXPECT_THROW(sources.add({"Plan", "X", SourceKind::Rational}), std::invalid_argument);
  EXPECT_THROW(sources.add({"Other", "S", SourceKind::Rational}), std::invalid_argument);
  EXPECT_THROW((void)sources.info(SourceId{7}), std::out_of_range);
}

TEST(ManualClock, MovesOnlyForward) {
  ManualClock clock;
  EXPECT_EQ(clock.now(), mission_start());
  clock.advance(seconds(2));
  EXPECT_EQ(clock.now(), at_seconds(2));
  EXPECT_THROW(clock.set(at_seconds(1)), std::invalid_argument);
  clock.sleep_until(at_seconds(100));  // never blocks
  EXPECT_EQ(clock.now(), at_seconds(2));
}

TEST(WallClock, StartsAtMissionStartAndAdvances) {
  const WallClock clock;
  const TimePoint a = clock.now();
  clock.sleep_until(a + Duration{2000});
  EXPECT_GE(clock.now() - a, Duration{2000});
  EXPECT_LT(a, at_seconds(1));
}

}  // namespace
}  // namespace mba
