// Publishing and subscribing in one process, on each QoS profile: what a
// reader gets, keeps and misses. Each test has a domain of its own.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "net/dds_error.hpp"
#include "net/fields.hpp"
#include "net/geometry_conversions.hpp"
#include "net/loopback_config.hpp"
#include "net/percept_conversions.hpp"
#include "net/reader.hpp"
#include "net/time_conversions.hpp"
#include "net/writer.hpp"
#include "take_until.hpp"
#include "test_domains.hpp"

namespace mba::net {
namespace {

using namespace std::chrono_literals;
using test::take_until;

TEST(Loopback, SensorDataScans) {
  const Participant p{test_domain::sensor_data, loopback_config()};
  const TopicNames names;
  Writer writer{p, names, topics::scan};
  Reader reader{p, names, topics::scan};
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  EXPECT_EQ(reader.matched_writers(), 1U);
  LaserScan scan;
  scan.range_max = 8.0;
  scan.angle_increment = 0.01;
  for (int i = 0; i < 3; ++i) {
    scan.stamp = at_seconds(i * 0.1);
    scan.ranges = {1.0 + i, 2.0, 8.0};
    EXPECT_TRUE(writer.write(to_ros_scan(scan)));
  }
  const auto got = take_until(reader, 3, 5s);
  ASSERT_EQ(got.size(), 3U);
  for (int i = 0; i < 3; ++i) {
    const LaserScan back = from_ros_scan(*got[static_cast<std::size_t>(i)]);
    EXPECT_EQ(back.stamp, at_seconds(i * 0.1));
    EXPECT_EQ(back.ranges, (std::vector<double>{1.0 + i, 2.0, 8.0}));
  }
}

TEST(Loopback, ReliableCommandsInOrder) {
  const Participant p{test_domain::reliable, loopback_config()};
  const TopicNames names;
  Writer writer{p, names, topics::cmd_vel};
  Reader reader{p, names, topics::cmd_vel};
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  for (int i = 0; i < 10; ++i) EXPECT_TRUE(writer.write(to_ros_twist({0.1 * i, -0.1 * i})));
  EXPECT_TRUE(writer.wait_for_acknowledgments(5s));
  const auto got = take_until(reader, 10, 5s);
  ASSERT_EQ(got.size(), 10U);
  for (int i = 0; i < 10; ++i)
    EXPECT_EQ(from_ros_twist(*got[static_cast<std::size_t>(i)]), (MotorCommand{0.1 * i, -0.1 * i}));
}

TEST(Loopback, ClockKeepsOnlyTheNewest) {
  const Participant p{test_domain::clock, loopback_config()};
  const TopicNames names;
  Writer writer{p, names, topics::clock};
  Reader reader{p, names, topics::clock};
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  for (int i = 1; i <= 5; ++i) EXPECT_TRUE(writer.write(to_ros_clock(at_seconds(i))));
  ASSERT_TRUE(reader.wait(5s));
  std::this_thread::sleep_for(50ms);
  const auto got = reader.take();
  ASSERT_EQ(got.size(), 1U);  // keep last 1
  EXPECT_EQ(from_ros_clock(*got[0]), at_seconds(5));
}

TEST(Loopback, LatchedPoseReachesALateReader) {
  const Participant p{test_domain::latched, loopback_config()};
  const TopicNames names;
  Writer writer{p, names, topics::amcl_pose};
  const PoseEstimate first{{{1.0, 1.0}, 0.0}, {}};
  const PoseEstimate last{{{2.0, 3.0}, 1.0}, {0.1, 0, 0, 0, 0.1, 0, 0, 0, 0.02}};
  EXPECT_TRUE(writer.write(to_ros_pose_estimate(at_seconds(1), first)));
  EXPECT_TRUE(writer.write(to_ros_pose_estimate(at_seconds(2), last)));
  Reader reader{p, names, topics::amcl_pose};  // joins after both were sent
  const auto got = take_until(reader, 1, 5s);
  ASSERT_EQ(got.size(), 1U);  // transient local, keep last 1: the last pose only
  const PoseEstimate back = from_ros_pose_estimate(*got[0]);
  EXPECT_EQ(back.pose.position, last.pose.position);
  EXPECT_EQ(back.covariance, last.covariance);
  EXPECT_EQ(from_ros_time(got[0]->header.stamp), at_seconds(2));
}

TEST(Loopback, MonitorHearsEveryPublisher) {
  const Participant p{test_domain::monitor, loopback_config()};
  const TopicNames names;
  Writer reliable{p, names, topics::odom};
  Writer best_effort{p, names, topics::odom, qos::sensor_data};
  Writer latched{p, names, topics::odom, qos::latched};
  Reader monitor{p, names, topics::odom, qos::monitor};
  ASSERT_TRUE(monitor.wait_for_writers(3, 5s));
  EXPECT_TRUE(reliable.write(to_ros_odometry({at_seconds(1), {{1, 0}, 0}, {}})));
  EXPECT_TRUE(best_effort.write(to_ros_odometry({at_seconds(2), {{2, 0}, 0}, {}})));
  EXPECT_TRUE(latched.write(to_ros_odometry({at_seconds(3), {{3, 0}, 0}, {}})));
  const auto got = take_until(monitor, 3, 5s);
  ASSERT_EQ(got.size(), 3U);
}

TEST(Loopback, ReliableReaderDoesNotHearBestEffortWriter) {
  // As in ROS 2: a subscriber asking for more than the publisher offers
  // does not match it.
  const Participant p{test_domain::incompatible, loopback_config()};
  const TopicNames names;
  Writer best_effort{p, names, topics::scan};
  Reader reliable{p, names, topics::scan, qos::reliable};
  EXPECT_FALSE(reliable.wait_for_writers(1, 300ms));
  EXPECT_EQ(best_effort.matched_readers(), 0U);
  EXPECT_TRUE(best_effort.write(to_ros_scan(LaserScan{})));
  EXPECT_FALSE(reliable.wait(200ms));
  EXPECT_TRUE(reliable.take().empty());
}

TEST(Loopback, HistoryDepthBoundsWhatIsKept) {
  const Participant p{test_domain::history_depth, loopback_config()};
  const TopicNames names;
  Writer writer{p, names, topics::scan};
  Reader reader{p, names, topics::scan};  // sensor data: keep last 5
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  LaserScan scan;
  for (int i = 0; i < 8; ++i) {
    scan.stamp = at_seconds(i);
    EXPECT_TRUE(writer.write(to_ros_scan(scan)));
  }
  ASSERT_TRUE(reader.wait(5s));
  std::this_thread::sleep_for(50ms);
  const auto got = reader.take();
  ASSERT_EQ(got.size(), 5U);
  for (std::size_t i = 0; i < 5; ++i)
    EXPECT_EQ(from_ros_time(got[i]->header.stamp), at_seconds(3 + static_cast<int>(i)));
  EXPECT_TRUE(reader.take().empty());
}

TEST(Loopback, MbaMessagesCarryTheirText) {
  const Participant p{test_domain::mba_messages, loopback_config()};
  const TopicNames names;
  Writer requests{p, names, topics::request};
  Reader request_reader{p, names, topics::request};
  Writer decisions{p, names, topics::decision};
  Reader decision_reader{p, names, topics::decision};
  ASSERT_TRUE(requests.wait_for_readers(1, 5s));
  ASSERT_TRUE(decisions.wait_for_readers(1, 5s));

  Sample<msgs::UserRequest> guard;
  assign(guard->request_id, "console-1");
  assign(guard->kind, "task");
  guard->priority = std::numeric_limits<double>::quiet_NaN();
  assign(guard->task_type, "Guard");
  assign(guard->params_json, R"({"area": "p6", "start": 480, "duration": 200})");
  EXPECT_TRUE(requests.write(guard));

  Sample<msgs::Decision> decision;
  decision->stamp = to_ros_time(at_seconds(252));
  assign(decision->selected, std::vector<std::string>{"A(S)", "E(E)", "G(O/p6)"});
  assign(decision->activated, std::vector<std::string>{"Avoid", "Goto"});
  assign(decision->exploited, std::vector<std::string>{"Goto"});
  EXPECT_TRUE(decisions.write(decision));

  const auto r = take_until(request_reader, 1, 5s);
  ASSERT_EQ(r.size(), 1U);
  EXPECT_EQ(text(r[0]->request_id), "console-1");
  EXPECT_EQ(text(r[0]->kind), "task");
  EXPECT_TRUE(std::isnan(r[0]->priority));
  EXPECT_EQ(text(r[0]->task_type), "Guard");
  EXPECT_EQ(text(r[0]->params_json), R"({"area": "p6", "start": 480, "duration": 200})");
  EXPECT_EQ(text(r[0]->target_id), "");
  EXPECT_FALSE(r[0]->planner_on);

  const auto d = take_until(decision_reader, 1, 5s);
  ASSERT_EQ(d.size(), 1U);
  EXPECT_EQ(from_ros_time(d[0]->stamp), at_seconds(252));
  EXPECT_EQ(strings(d[0]->selected), (std::vector<std::string>{"A(S)", "E(E)", "G(O/p6)"}));
  EXPECT_EQ(strings(d[0]->activated), (std::vector<std::string>{"Avoid", "Goto"}));
  EXPECT_EQ(strings(d[0]->exploited), (std::vector<std::string>{"Goto"}));
}

TEST(Loopback, RemappedTopicIsAnotherTopic) {
  const Participant p{test_domain::remapped, loopback_config()};
  TopicNames robot1;
  robot1.remap("cmd_vel:=/robot1/cmd_vel");
  const TopicNames plain;
  Writer writer{p, robot1, topics::cmd_vel};
  EXPECT_EQ(writer.topic_name(), "rt/robot1/cmd_vel");
  Reader elsewhere{p, plain, topics::cmd_vel};
  Reader<ros::Twist> there{p, "rt/robot1/cmd_vel", qos::reliable};
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  EXPECT_TRUE(writer.write(to_ros_twist({0.2, 0.0})));
  EXPECT_EQ(take_until(there, 1, 5s).size(), 1U);
  EXPECT_EQ(elsewhere.matched_writers(), 0U);
  EXPECT_TRUE(elsewhere.take().empty());
}

TEST(Loopback, OneConfiguredParticipantPerDomainAndProcess) {
  const Participant p{test_domain::participant_twice, loopback_config()};
  EXPECT_THROW(Participant(test_domain::participant_twice, loopback_config()), DdsError);
  EXPECT_THROW(Participant(233), DdsError);
}

}  // namespace
}  // namespace mba::net
