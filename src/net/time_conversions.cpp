#include "net/time_conversions.hpp"

#include <cmath>
#include <cstdint>

namespace mba::net {
namespace {

constexpr std::int64_t nanos_per_second = 1'000'000'000;

// Splits nanoseconds into ROS 2's {sec, nanosec}, flooring so that nanosec
// is never negative.
ros::Time from_nanoseconds(std::int64_t ns) {
  std::int64_t sec = ns / nanos_per_second;
  std::int64_t rest = ns % nanos_per_second;
  if (rest < 0) {
    rest += nanos_per_second;
    --sec;
  }
  return {static_cast<std::int32_t>(sec), static_cast<std::uint32_t>(rest)};
}

std::int64_t to_nanoseconds(const ros::Time& t) {
  return static_cast<std::int64_t>(t.sec) * nanos_per_second + static_cast<std::int64_t>(t.nanosec);
}

}  // namespace

ros::Time to_ros_time(TimePoint t) { return from_nanoseconds(t.time_since_epoch().count() * 1000); }

TimePoint from_ros_time(const ros::Time& t) {
  const std::int64_t ns = to_nanoseconds(t);
  // Round half away from zero to the microsecond.
  const std::int64_t us = ns >= 0 ? (ns + 500) / 1000 : -((-ns + 500) / 1000);
  return TimePoint{Duration{us}};
}

ros::Time ros_time_from_seconds(double seconds) {
  return from_nanoseconds(static_cast<std::int64_t>(std::llround(seconds * 1e9)));
}

double ros_time_seconds(const ros::Time& t) {
  return static_cast<double>(t.sec) + static_cast<double>(t.nanosec) * 1e-9;
}

}  // namespace mba::net
