// Messages printed as `ros2 topic echo` prints them.
#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "net/fields.hpp"
#include "net/message_yaml.hpp"
#include "net/sample.hpp"
#include "net/yaml_text.hpp"

namespace mba::net {
namespace {

TEST(MessageYaml, Twist) {
  const ros::Twist t{{0.5, 0.0, 0.0}, {0.0, 0.0, -0.25}};
  EXPECT_EQ(to_yaml(t),
            "linear:\n  x: 0.5\n  y: 0.0\n  z: 0.0\n"
            "angular:\n  x: 0.0\n  y: 0.0\n  z: -0.25\n");
}

TEST(MessageYaml, LaserScanWithHeaderAndArrays) {
  Sample<ros::LaserScan> scan;
  scan->header.stamp = {12, 500};
  assign(scan->header.frame_id, "base_scan");
  scan->range_max = 8.0f;
  scan->angle_increment = 0.1f;
  assign(scan->ranges, std::vector<float>{1.0f, std::numeric_limits<float>::infinity()});
  const std::string y = to_yaml(*scan);
  EXPECT_TRUE(y.starts_with("header:\n  stamp:\n    sec: 12\n    nanosec: 500\n  frame_id: base_scan\n")) << y;
  EXPECT_NE(y.find("angle_increment: 0.1\n"), std::string::npos) << y;
  EXPECT_NE(y.find("range_max: 8.0\n"), std::string::npos) << y;
  EXPECT_NE(y.find("ranges:\n- 1.0\n- .inf\nintensities: []\n"), std::string::npos) << y;
}

TEST(MessageYaml, StringsAreQuotedOnlyWhenNeeded) {
  Sample<msgs::RequestAnswer> a;
  assign(a->request_id, "r1");
  a->accepted = false;
  assign(a->reason, "guard area: unknown waypoint 'p42'");
  EXPECT_EQ(to_yaml(*a),
            "request_id: r1\naccepted: false\ntask_id: 0\nreason: 'guard area: unknown waypoint ''p42'''\n");
  Sample<ros::BatteryState> b;
  EXPECT_NE(to_yaml(*b).find("location: ''\n"), std::string::npos);
}

TEST(MessageYaml, TextOfSeveralLinesIsABlock) {
  Sample<msgs::PlanningRequest> call;
  assign(call->call_id, "c1");
  assign(call->domain, "(define (domain mba)\n  (:requirements :typing))\n");
  assign(call->problem, "");
  call->time_limit = 5.0;
  call->max_expansions = 20000;
  EXPECT_EQ(to_yaml(*call),
            "call_id: c1\ndomain: |\n  (define (domain mba)\n    (:requirements :typing))\nproblem: ''\n"
            "time_limit: 5.0\nanytime: false\nmax_expansions: 20000\n");
}

TEST(MessageYaml, Decision) {
  Sample<msgs::Decision> d;
  d->stamp = {252, 0};
  assign(d->selected, std::vector<std::string>{"G(O/p6)"});
  assign(d->exploited, std::vector<std::string>{"Goto", "Avoid"});
  EXPECT_EQ(to_yaml(*d),
            "stamp:\n  sec: 252\n  nanosec: 0\nselected:\n- G(O/p6)\nactivated: []\nexploited:\n- Goto\n- Avoid\n");
}

TEST(MessageYaml, NumbersAsPythonWritesThem) {
  EXPECT_EQ(python_number(1.0), "1.0");
  EXPECT_EQ(python_number(-0.25), "-0.25");
  EXPECT_EQ(python_number(0.1f), "0.1");
  EXPECT_EQ(python_number(1e20), "1e+20");
  EXPECT_EQ(python_number(std::numeric_limits<double>::quiet_NaN()), ".nan");
  EXPECT_EQ(python_number(-std::numeric_limits<double>::infinity()), "-.inf");
}

}  // namespace
}  // namespace mba::net
