#pragma once

#include <dds/dds.h>

#include <cstdint>
#include <string_view>

#include "net/entity.hpp"

namespace mba::net {

// MBA's presence on one DDS domain (ROS_DOMAIN_ID): the DomainParticipant
// that its readers and writers belong to. One per domain in a process, as
// with ROS 2: a process's modules share it. Readers and writers must not
// outlive it (deleting it deletes them).
class Participant {
 public:
  // With the Cyclone configuration of the environment (CYCLONEDDS_URI), as
  // any ROS 2 node on Cyclone starts.
  explicit Participant(std::uint32_t domain);
  // With this Cyclone configuration, whatever the environment says: XML text
  // (<CycloneDDS>...</CycloneDDS>, e.g. loopback_config()) or file://PATH.
  // Throws DdsError when another participant of this process already holds
  // the domain: Cyclone keeps one configuration per domain and process.
  Participant(std::uint32_t domain, std::string_view config);
  // Readers and writers hold on to it: it stays where it was made.
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  [[nodiscard]] dds_entity_t handle() const { return participant_.get(); }
  [[nodiscard]] std::uint32_t domain() const { return domain_id_; }

 private:
  std::uint32_t domain_id_;
  Entity domain_;  // set only with an explicit configuration; deleted after the participant
  Entity participant_;
};

}  // namespace mba::net
