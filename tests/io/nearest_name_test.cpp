#include <gtest/gtest.h>

#include "io/nearest_name.hpp"

namespace mba {
namespace {

TEST(NearestName, IsAMisspellingOrNothing) {
  const std::vector<std::string> known{"low_battery", "dock_margin", "dock_reserve", "period"};
  EXPECT_EQ(nearest_name("low_batery", known), "low_battery");
  EXPECT_EQ(nearest_name("dock_reserv", known), "dock_reserve");
  EXPECT_EQ(nearest_name("perid", known), "period");
  EXPECT_EQ(nearest_name("speed", known), std::nullopt) << "too far from every name";
  EXPECT_EQ(nearest_name("x", {}), std::nullopt);
}

TEST(NearestName, SaysDidYouMeanOnlyForAMisspelling) {
  EXPECT_EQ(did_you_mean("plannr", {"planner", "people"}), ", did you mean 'planner'?");
  EXPECT_EQ(did_you_mean("zzz", {"planner", "people"}), "");
}

}  // namespace
}  // namespace mba
