#include <gtest/gtest.h>

#include "application/paper_application.hpp"
#include "motivations/framework_tasks.hpp"
#include "office_world.hpp"
#include "scenario/standstill_watch.hpp"

namespace mba {
namespace {

// The office (p1 at (3.25, 4.5), p3 at (22.75, 4.5), p6 at (35, 13)) and a
// workspace to open and close tasks in.
class Standstill : public ::testing::Test, protected test::OfficeWorld {
 protected:
  Standstill() { tasks::register_tasks(types, application); }

  TaskId deliver(const std::string& from, const std::string& to) {
    return dtw.add(obey, {std::string{"Deliver-Message"},
                          {{"from", WaypointRef{from}}, {"to", WaypointRef{to}}, {"stage", std::string{"get"}}}});
  }
  TaskId guard(const std::string& area, double start) {
    return dtw.add(obey, {std::string{"Guard"},
                          {{"area", WaypointRef{area}}, {"start", at_seconds(start)}, {"duration", seconds(60)}}});
  }
  // Checks once a second over [from, to) with the robot at `at`.
  void stand(double from, double to, Vec2 at) {
    for (double t = from; t < to; t += 1.0) watch.check(at_seconds(t), at);
  }

  TaskTypeRegistry types;
  SourceRegistry sources;
  SourceId obey = sources.add({"Obey", "O", SourceKind::Instinctual});
  ManualClock clock;
  TaskWorkspace dtw{types, sources, clock};
  StandstillWatch watch{dtw, world};
};

constexpr Vec2 kCorridor{20.0, 10.0};

TEST_F(Standstill, WithNothingToDoStandingIsNotCounted) {
  stand(0, 100, kCorridor);
  EXPECT_EQ(watch.longest(), Duration{});
  EXPECT_FALSE(watch.longest_began());
}

TEST_F(Standstill, StandingWithADeliveryOpenIsCounted) {
  deliver("p3", "p8");
  stand(10, 101, kCorridor);  // checked from 10 to 100: ninety seconds
  EXPECT_EQ(watch.longest(), seconds(90));
  EXPECT_EQ(watch.longest_began(), at_seconds(10));
}

TEST_F(Standstill, AtThePlaceATaskNeedsStandingIsWork) {
  deliver("p3", "p8");
  stand(0, 100, {22.75, 4.5});   // getting the message at p3
  stand(100, 120, {23.5, 4.5});  // within p3's radius and the 0.3 m of slack
  const TaskId g = guard("p6", 500);
  dtw.set_status(g, TaskStatus::Active);
  stand(120, 300, {35.0, 13.2});  // at the Guard's area long before its start
  EXPECT_EQ(watch.longest(), Duration{});
}

TEST_F(Standstill, TurningOnTheSpotIsStandingAndMovingOffEndsIt) {
  deliver("p3", "p8");
  // Jostled within 0.25 m of where it stopped: one stand, 0 to 40.
  for (int t = 0; t <= 40; ++t) watch.check(at_seconds(t), kCorridor + Vec2{(t % 3) * 0.1, (t % 2) * 0.1});
  EXPECT_EQ(watch.longest(), seconds(40));
  // Driving on at 0.5 m/s: no stand at all.
  for (int t = 41; t <= 100; ++t) watch.check(at_seconds(t), kCorridor + Vec2{0.5 * (t - 40), 0.0});
  EXPECT_EQ(watch.longest(), seconds(40));
  // Stopped again, for longer: the longest is this one, from when it stopped.
  stand(101, 162, kCorridor + Vec2{30.5, 0.0});
  EXPECT_EQ(watch.longest(), seconds(60));
  EXPECT_EQ(watch.longest_began(), at_seconds(101));
}

TEST_F(Standstill, ATaskEndingEndsTheStand) {
  const TaskId d = deliver("p3", "p8");
  stand(0, 31, kCorridor);
  dtw.set_status(d, TaskStatus::Succeeded);
  stand(31, 200, kCorridor);
  EXPECT_EQ(watch.longest(), seconds(30));
}

}  // namespace
}  // namespace mba
