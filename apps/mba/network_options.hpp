#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "net/participant.hpp"
#include "net/topic_names.hpp"

namespace mba::cli {

// How a command meets the network, as a ROS 2 node does: the DDS domain
// (ROS_DOMAIN_ID by default), topic remapping, and, for tests and single
// machines, traffic kept on loopback.
struct NetworkOptions {
  std::optional<int> domain;
  std::vector<std::string> remaps;
  bool loopback = false;
};

void add_network_options(CLI::App& command, NetworkOptions& options);
// Throws std::invalid_argument for a bad ROS_DOMAIN_ID or remapping rule.
[[nodiscard]] std::unique_ptr<net::Participant> make_participant(const NetworkOptions& options);
[[nodiscard]] net::TopicNames topic_names(const NetworkOptions& options);

}  // namespace mba::cli
