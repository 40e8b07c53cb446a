#pragma once

#include <dds/dds.h>

#include <string>
#include <vector>

#include "net/participant.hpp"

namespace mba::net::test {

// A type as DDS describes it to the other side in discovery (the XTypes
// COMPLETE type object that idlc put in the topic descriptor): its name,
// whether it is final (plain CDR, as ROS 2), and each member in order as
// "name: type", with types written as in IDL ("int32", "double[36]",
// "sequence<float>", "string", or a nested type's full name).
struct TypeLayout {
  std::string name;
  bool final = false;
  std::vector<std::string> members;
};

[[nodiscard]] TypeLayout type_layout(const Participant& participant, const dds_topic_descriptor_t& type);

}  // namespace mba::net::test
