#include <gtest/gtest.h>

#include <numbers>

#include "geometry/angle.hpp"
#include "geometry/mission_time.hpp"
#include "geometry/pose.hpp"

namespace mba {
namespace {

constexpr double pi = std::numbers::pi;

TEST(Angle, NormalizeWrapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(normalize_angle(0.0), 0.0);
  EXPECT_DOUBLE_EQ(normalize_angle(pi), pi);
  EXPECT_DOUBLE_EQ(normalize_angle(-pi), pi);
  EXPECT_NEAR(normalize_angle(3 * pi), pi, 1e-12);
  EXPECT_NEAR(normalize_angle(2 * pi + 0.5), 0.5, 1e-12);
  EXPECT_NEAR(normalize_angle(-2 * pi - 0.5), -0.5, 1e-12);
}

TEST(Angle, DifferenceTakesTheShortWayRound) {
  EXPECT_NEAR(angle_difference(deg_to_rad(170), deg_to_rad(-170)), deg_to_rad(-20), 1e-12);
  EXPECT_NEAR(angle_difference(deg_to_rad(-170), deg_to_rad(170)), deg_to_rad(20), 1e-12);
  EXPECT_NEAR(rad_to_deg(deg_to_rad(33.0)), 33.0, 1e-12);
}

TEST(Pose, ComposeAndBetweenAreInverse) {
  const Pose2 a{{1.0, 2.0}, pi / 2};
  const Pose2 local{{1.0, 0.0}, pi / 4};
  const Pose2 b = a.compose(local);
  EXPECT_NEAR(b.position.x, 1.0, 1e-12);
  EXPECT_NEAR(b.position.y, 3.0, 1e-12);
  EXPECT_NEAR(b.theta, 3 * pi / 4, 1e-12);
  const Pose2 back = a.between(b);
  EXPECT_NEAR(back.position.x, 1.0, 1e-12);
  EXPECT_NEAR(back.position.y, 0.0, 1e-12);
  EXPECT_NEAR(back.theta, pi / 4, 1e-12);
}

TEST(Vec2, Arithmetic) {
  const Vec2 a{3.0, 4.0};
  EXPECT_DOUBLE_EQ(a.norm(), 5.0);
  EXPECT_EQ(a + (Vec2{1, 1}), (Vec2{4, 5}));
  EXPECT_EQ(a * 2.0, (Vec2{6, 8}));
  EXPECT_DOUBLE_EQ(a.dot({1, 0}), 3.0);
  EXPECT_DOUBLE_EQ(a.cross({1, 0}), -4.0);
  EXPECT_DOUBLE_EQ(distance({0, 0}, a), 5.0);
}

TEST(MissionTime, FormatsAsThePapersTables) {
  EXPECT_EQ(format_mm_ss(at_seconds(0)), "00:00");
  EXPECT_EQ(format_mm_ss(at_seconds(200)), "03:20");
  EXPECT_EQ(format_mm_ss(at_seconds(252.9)), "04:12");
  EXPECT_EQ(format_mm_ss(at_seconds(75 * 60 + 10)), "75:10");
  EXPECT_EQ(format_mm_ss(at_seconds(-61)), "-01:01");
}

TEST(MissionTime, ParsesMinutesAndSecondsOrPlainSeconds) {
  EXPECT_EQ(parse_mission_time("3:20"), at_seconds(200));
  EXPECT_EQ(parse_mission_time("03:20"), at_seconds(200));
  EXPECT_EQ(parse_mission_time("26:29.5"), at_seconds(26 * 60 + 29.5));
  EXPECT_EQ(parse_mission_time("200"), at_seconds(200));
  EXPECT_EQ(parse_mission_time("12.5"), at_seconds(12.5));
}

TEST(MissionTime, RefusesWhatIsNotATime) {
  for (const char* bad : {"", "abc", "-3", "1:60", "1.5:00", ":30", "3:", "3:2x", "1:-5", "nan", "inf"}) {
    EXPECT_FALSE(parse_mission_time(bad).has_value()) << bad;
  }
}

TEST(MissionTime, SecondsRoundTripToTheMicrosecond) {
  EXPECT_EQ(seconds(1.5).count(), 1'500'000);
  EXPECT_EQ(seconds(1e-6).count(), 1);
  EXPECT_DOUBLE_EQ(to_seconds(seconds(989.25)), 989.25);
}

}  // namespace
}  // namespace mba
