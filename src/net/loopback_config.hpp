#pragma once

#include <string_view>

namespace mba::net {

// A Cyclone DDS configuration that keeps every packet on this machine: the
// loopback interface only, no multicast, 127.0.0.1 the only peer, and
// participant indices chosen automatically so that unicast discovery finds
// the other processes (up to ten per domain). Tests run on it, each on a
// domain of its own, so that they never hear each other nor anything else.
// tools/cyclonedds-loopback.xml is the same text, for CYCLONEDDS_URI.
[[nodiscard]] std::string_view loopback_config();

}  // namespace mba::net
