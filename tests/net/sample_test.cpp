// Owning messages and filling their strings and sequences (the sanitizer
// builds check that nothing leaks or is freed twice).
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "net/fields.hpp"
#include "net/mba_messages.hpp"
#include "net/ros_messages.hpp"
#include "net/sample.hpp"

namespace mba::net {
namespace {

TEST(Sample, StartsEmptyAndReadsAsEmpty) {
  const Sample<ros::LaserScan> scan;
  EXPECT_EQ(text(scan->header.frame_id), "");
  EXPECT_TRUE(elements(scan->ranges).empty());
  EXPECT_EQ(scan->range_max, 0.0f);
}

TEST(Sample, StringsAreReplaced) {
  Sample<msgs::RequestAnswer> answer;
  assign(answer->reason, "first");
  assign(answer->reason, "a longer second reason");
  EXPECT_EQ(text(answer->reason), "a longer second reason");
  assign(answer->reason, "");
  EXPECT_EQ(text(answer->reason), "");
}

TEST(Sample, SequencesAreReplacedAndConverted) {
  Sample<ros::LaserScan> scan;
  assign(scan->ranges, std::vector<double>{1.5, 2.5, 3.5});
  ASSERT_EQ(elements(scan->ranges).size(), 3U);
  EXPECT_EQ(elements(scan->ranges)[2], 3.5f);
  assign(scan->ranges, std::vector<float>{});
  EXPECT_TRUE(elements(scan->ranges).empty());
  assign(scan->intensities, std::vector<int>{7});
  EXPECT_EQ(elements(scan->intensities)[0], 7.0f);
}

TEST(Sample, SequencesOfStrings) {
  Sample<msgs::Decision> decision;
  assign(decision->selected, std::vector<std::string>{"G(O/p6)", "D(O/p3,p8)"});
  assign(decision->activated, std::vector<std::string_view>{"Goto"});
  EXPECT_EQ(strings(decision->selected), (std::vector<std::string>{"G(O/p6)", "D(O/p3,p8)"}));
  EXPECT_EQ(strings(decision->activated), (std::vector<std::string>{"Goto"}));
  EXPECT_TRUE(strings(decision->exploited).empty());
  clear(decision->selected);
  EXPECT_TRUE(strings(decision->selected).empty());
}

TEST(Sample, MovesOwnership) {
  Sample<msgs::UserRequest> a;
  assign(a->request_id, "r1");
  Sample<msgs::UserRequest> b = std::move(a);
  EXPECT_EQ(text(b->request_id), "r1");
  EXPECT_EQ(a->request_id, nullptr);  // NOLINT(bugprone-use-after-move): moved-from is empty
  Sample<msgs::UserRequest> c;
  assign(c->request_id, "r2");
  c = std::move(b);
  EXPECT_EQ(text(c->request_id), "r1");
  std::vector<Sample<msgs::UserRequest>> many(3);
  for (auto& s : many) assign(s->kind, "guard");
  many.resize(20);
  EXPECT_EQ(text(many[2]->kind), "guard");
}

}  // namespace
}  // namespace mba::net
