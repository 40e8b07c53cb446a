// `mba echo` as a user runs it, in a process of its own, hearing this test
// over UDP on 127.0.0.1 (--loopback).
#include <gtest/gtest.h>

#include <chrono>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "net/geometry_conversions.hpp"
#include "net/loopback_config.hpp"
#include "net/percept_conversions.hpp"
#include "net/writer.hpp"
#include "spawned_process.hpp"
#include "temp_dir.hpp"
#include "test_domains.hpp"

namespace mba::net {
namespace {

using namespace std::chrono_literals;

// `mba ARGS`, started in a process group of its own, its stdout and stderr
// into a file of the test's own: the test talks to it while it runs.
class MbaProcess {
 public:
  // `environment`: NAME=VALUE settings for it.
  explicit MbaProcess(const std::string& args, const std::vector<std::string>& environment = {})
      : process_(words_of(std::string{MBA_CLI} + " " + args), folder_ / "output.txt", environment) {}

  // Everything it printed, once it has exited (60 s at most, then it is
  // stopped), and its exit status.
  std::string output() {
    if (const auto status = process_.wait_exit(60s)) {
      status_ = *status;
    } else {
      status_ = process_.stop(SIGKILL);
    }
    return process_.output();
  }
  [[nodiscard]] int status() const { return status_; }

 private:
  static std::vector<std::string> words_of(const std::string& line) {
    std::vector<std::string> words;
    std::istringstream in(line);
    for (std::string w; in >> w;) words.push_back(w);
    return words;
  }
  test::TempDir folder_{"mba-echo"};
  test::SpawnedProcess process_;
  int status_ = -1;
};

TEST(EchoCommand, PrintsTwistsAsRos2TopicEchoDoes) {
  MbaProcess echo{"echo cmd_vel --loopback --domain " + std::to_string(test_domain::echo_twist) +
                  " --count 2 --timeout 30"};
  const Participant p{test_domain::echo_twist, loopback_config()};
  Writer writer{p, TopicNames{}, topics::cmd_vel};
  ASSERT_TRUE(writer.wait_for_readers(1, 30s));
  EXPECT_TRUE(writer.write(to_ros_twist({0.5, 0.0})));
  EXPECT_TRUE(writer.write(to_ros_twist({0.0, -0.25})));
  const std::string out = echo.output();
  EXPECT_EQ(echo.status(), 0) << out;
  EXPECT_EQ(out,
            "linear:\n  x: 0.5\n  y: 0.0\n  z: 0.0\nangular:\n  x: 0.0\n  y: 0.0\n  z: 0.0\n---\n"
            "linear:\n  x: 0.0\n  y: 0.0\n  z: 0.0\nangular:\n  x: 0.0\n  y: 0.0\n  z: -0.25\n---\n");
}

TEST(EchoCommand, ReadsRosDomainIdAndRemaps) {
  const std::uint32_t domain = test_domain::echo_environment;
  MbaProcess echo{"echo /clock --remap /clock:=/sim/clock --loopback --count 1 --timeout 30",
                  {"ROS_DOMAIN_ID=" + std::to_string(domain)}};
  const Participant p{domain, loopback_config()};
  Writer<ros::Clock> writer{p, "rt/sim/clock", qos::clock};
  ASSERT_TRUE(writer.wait_for_readers(1, 30s));
  // Best effort: what goes out before the reader knows this writer is lost,
  // so the clock ticks (the same time) until echo has one and leaves.
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  while (writer.matched_readers() > 0 && std::chrono::steady_clock::now() < deadline) {
    EXPECT_TRUE(writer.write(to_ros_clock(at_seconds(61.5))));
    std::this_thread::sleep_for(20ms);
  }
  const std::string out = echo.output();
  EXPECT_EQ(echo.status(), 0) << out;
  EXPECT_EQ(out, "clock:\n  sec: 61\n  nanosec: 500000000\n---\n");
}

TEST(EchoCommand, TimeoutWithoutMessagesExitsOne) {
  MbaProcess echo{"echo odom --loopback --domain " + std::to_string(test_domain::echo_timeout) + " --timeout 0.3"};
  EXPECT_EQ(echo.output(), "");
  EXPECT_EQ(echo.status(), 1);
}

TEST(EchoCommand, UnknownTopicExitsTwoAndNamesTheKnownOnes) {
  MbaProcess echo{"echo chatter --timeout 1"};
  const std::string out = echo.output();
  EXPECT_EQ(echo.status(), 2);
  EXPECT_NE(out.find("mba echo: unknown topic 'chatter' (known: cmd_vel, scan, odom"), std::string::npos) << out;
}

TEST(EchoCommand, BadRemappingExitsTwo) {
  MbaProcess echo{"echo scan --remap scan --timeout 1"};
  const std::string out = echo.output();
  EXPECT_EQ(echo.status(), 2);
  EXPECT_NE(out.find("expected FROM:=TO"), std::string::npos) << out;
}

TEST(EchoCommand, HelpListsTopicsWithTypesAndQos) {
  MbaProcess echo{"echo --help"};
  const std::string out = echo.output();
  EXPECT_EQ(echo.status(), 0);
  EXPECT_NE(out.find("cmd_vel"), std::string::npos) << out;
  EXPECT_NE(out.find("geometry_msgs/msg/Twist"), std::string::npos) << out;
  EXPECT_NE(out.find("sensor_msgs/msg/LaserScan"), std::string::npos) << out;
  EXPECT_NE(out.find("best effort, volatile, keep last 5"), std::string::npos) << out;
  EXPECT_NE(out.find("mba/planning_result"), std::string::npos) << out;
}

}  // namespace
}  // namespace mba::net
