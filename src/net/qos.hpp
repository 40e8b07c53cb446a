#pragma once

#include <dds/dds.h>

#include <memory>
#include <string>

namespace mba::net {

enum class Reliability { BestEffort, Reliable };
enum class Durability { Volatile, TransientLocal };

// The QoS settings that decide whether a ROS 2 publisher and subscriber
// match and what they keep: reliability, durability and a keep-last history
// of `depth` samples. A reader matches a writer when it asks for no more than
// the writer offers: a best-effort reader hears a reliable writer but not the
// other way round; a volatile reader hears a transient-local writer.
struct QosProfile {
  Reliability reliability = Reliability::Reliable;
  Durability durability = Durability::Volatile;
  int depth = 10;

  friend constexpr bool operator==(const QosProfile&, const QosProfile&) = default;
};

// The profiles of ROS 2 (rmw's qos_profiles.h and rclcpp's QoS classes) that
// MBA's topics use, and one of MBA's for listening.
namespace qos {
// rmw_qos_profile_sensor_data: a late scan is worth less than the next one.
inline constexpr QosProfile sensor_data{Reliability::BestEffort, Durability::Volatile, 5};
// rmw_qos_profile_default: commands, odometry, everything else.
inline constexpr QosProfile reliable{Reliability::Reliable, Durability::Volatile, 10};
// rclcpp::ClockQoS: what a node with use_sim_time subscribes to /clock with;
// only the newest time matters.
inline constexpr QosProfile clock{Reliability::BestEffort, Durability::Volatile, 1};
// Transient local, keep last 1, as AMCL publishes amcl_pose: a subscriber
// that joins late still gets the last pose.
inline constexpr QosProfile latched{Reliability::Reliable, Durability::TransientLocal, 1};
// For observers such as `mba echo`: best effort and volatile ask for the
// least, so they match every publisher whatever it offers.
inline constexpr QosProfile monitor{Reliability::BestEffort, Durability::Volatile, 100};
}  // namespace qos

// The same profile, keeping the last `depth` messages.
[[nodiscard]] constexpr QosProfile with_depth(QosProfile profile, int depth) {
  profile.depth = depth;
  return profile;
}

// "reliable, volatile, keep last 10", for docs and messages.
[[nodiscard]] std::string describe(const QosProfile& profile);

// A Cyclone QoS object made from a profile, for creating readers and writers.
class Qos {
 public:
  explicit Qos(const QosProfile& profile);
  [[nodiscard]] const dds_qos_t* get() const { return qos_.get(); }

 private:
  struct Deleter {
    void operator()(dds_qos_t* q) const { dds_delete_qos(q); }
  };
  std::unique_ptr<dds_qos_t, Deleter> qos_;
};

}  // namespace mba::net
