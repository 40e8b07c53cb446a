#include "net/qos.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace mba::net {

std::string describe(const QosProfile& profile) {
  return fmt::format("{}, {}, keep last {}", profile.reliability == Reliability::Reliable ? "reliable" : "best effort",
                     profile.durability == Durability::Volatile ? "volatile" : "transient local", profile.depth);
}

// The settings follow rmw_cyclonedds (ROS 2's Cyclone layer), so that a ROS 2
// node and MBA see the same behaviour on either side of a topic.
Qos::Qos(const QosProfile& profile) : qos_(dds_create_qos()) {
  if (profile.depth < 1)
    throw std::invalid_argument(fmt::format("QoS history depth {} is not positive", profile.depth));
  dds_qset_history(qos_.get(), DDS_HISTORY_KEEP_LAST, profile.depth);
  // rmw blocks a reliable writer whose history is full for ever; MBA's
  // writers sit in decision loops and give up after 100 ms instead
  // (Writer::write says so). Keep-last writers seldom block at all.
  if (profile.reliability == Reliability::Reliable)
    dds_qset_reliability(qos_.get(), DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  else
    dds_qset_reliability(qos_.get(), DDS_RELIABILITY_BEST_EFFORT, 0);
  if (profile.durability == Durability::TransientLocal) {
    // Cyclone keeps historical data by the durability service's history,
    // not the writer's: the same depth, as rmw sets it.
    dds_qset_durability(qos_.get(), DDS_DURABILITY_TRANSIENT_LOCAL);
    dds_qset_durability_service(qos_.get(), 0, DDS_HISTORY_KEEP_LAST, profile.depth, DDS_LENGTH_UNLIMITED,
                                DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  } else {
    dds_qset_durability(qos_.get(), DDS_DURABILITY_VOLATILE);
  }
  // A keyless topic has one instance: a writer that goes must not dispose it
  // for everyone (rmw disables it too).
  dds_qset_writer_data_lifecycle(qos_.get(), false);
  // ROS 2 speaks plain CDR (XCDR1) only; say so rather than rely on the default.
  const dds_data_representation_id_t xcdr1[] = {DDS_DATA_REPRESENTATION_XCDR1};
  dds_qset_data_representation(qos_.get(), 1, xcdr1);
}

}  // namespace mba::net
