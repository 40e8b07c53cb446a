// `mba echo` as a user runs it, in a process of its own, hearing this test
// over UDP on 127.0.0.1 (--loopback).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include "net/geometry_conversions.hpp"
#include "net/loopback_config.hpp"
#include "net/percept_conversions.hpp"
#include "net/writer.hpp"
#include "test_domains.hpp"

namespace mba::net {
namespace {

using namespace std::chrono_literals;

// `mba ARGS 2>&1`, started: the test talks to it while it runs.
class MbaProcess {
 public:
  // `environment`: NAME=VALUE assignments for it, as a shell takes them.
  explicit MbaProcess(const std::string& args, const std::string& environment = "")
      : pipe_(popen((environment + " " + MBA_CLI + " " + args + " 2>&1").c_str(), "r")) {}
  MbaProcess(const MbaProcess&) = delete;
  MbaProcess& operator=(const MbaProcess&) = delete;
  ~MbaProcess() {
    if (pipe_ != nullptr) (void)pclose(pipe_);
  }

  // Everything it printed, once it has exited, and its exit status.
  std::string output() {
    std::string out;
    char buf[4096];
    std::size_t n = 0;
    while ((n = std::fread(buf, 1, sizeof buf, pipe_)) > 0) out.append(buf, n);
    const int status = pclose(pipe_);
    pipe_ = nullptr;
    status_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return out;
  }
  [[nodiscard]] int status() const { return status_; }

 private:
  FILE* pipe_;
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
                  "ROS_DOMAIN_ID=" + std::to_string(domain)};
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
