#include "network_options.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <stdexcept>

#include "net/loopback_config.hpp"

namespace mba::cli {
namespace {

// ROS 2's own variable for the domain, as `ros2 topic echo` reads it.
int default_domain() {
  const char* env = std::getenv("ROS_DOMAIN_ID");
  if (env == nullptr || *env == '\0') return 0;
  char* end = nullptr;
  const long id = std::strtol(env, &end, 10);
  if (*end != '\0' || id < 0 || id > 232)
    throw std::invalid_argument(fmt::format("ROS_DOMAIN_ID '{}' is not a domain id (0 to 232)", env));
  return static_cast<int>(id);
}

}  // namespace

void add_network_options(CLI::App& command, NetworkOptions& o) {
  command.add_option("--domain", o.domain, "DDS domain id (default: ROS_DOMAIN_ID, else 0)")->check(CLI::Range(0, 232));
  command.add_option("--remap", o.remaps, "FROM:=TO, as ROS 2's --remap (e.g. scan:=/robot1/scan); repeatable");
  command.add_flag("--loopback", o.loopback,
                   "Stay on this machine (tools/cyclonedds-loopback.xml) instead of CYCLONEDDS_URI's configuration");
}

std::unique_ptr<net::Participant> make_participant(const NetworkOptions& o) {
  const auto domain = static_cast<std::uint32_t>(o.domain ? *o.domain : default_domain());
  return o.loopback ? std::make_unique<net::Participant>(domain, net::loopback_config())
                    : std::make_unique<net::Participant>(domain);
}

net::TopicNames topic_names(const NetworkOptions& o) {
  net::TopicNames names;
  for (const auto& rule : o.remaps) names.remap(rule);
  return names;
}

}  // namespace mba::cli
