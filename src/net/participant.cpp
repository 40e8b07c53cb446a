#include "net/participant.hpp"

#include <fmt/format.h>

#include <string>

#include "net/dds_error.hpp"

namespace mba::net {
namespace {

// Cyclone's default ports are 7400 + 250 * domain + ...: above 232 they
// leave the 16-bit range (ROS 2 documents the same bound).
constexpr std::uint32_t max_domain = 232;

void check_domain(std::uint32_t domain) {
  if (domain > max_domain)
    throw DdsError(fmt::format("DDS domain {} (ids go from 0 to {})", domain, max_domain), DDS_RETCODE_BAD_PARAMETER);
}

}  // namespace

Participant::Participant(std::uint32_t domain) : domain_id_(domain) {
  check_domain(domain);
  participant_ = Entity{check(dds_create_participant(domain, nullptr, nullptr),
                              fmt::format("creating a participant on DDS domain {}", domain))};
}

Participant::Participant(std::uint32_t domain, std::string_view config) : domain_id_(domain) {
  check_domain(domain);
  const std::string text{config};
  domain_ = Entity{check(dds_create_domain(domain, text.c_str()),
                         fmt::format("creating DDS domain {} with its own configuration", domain))};
  participant_ = Entity{check(dds_create_participant(domain, nullptr, nullptr),
                              fmt::format("creating a participant on DDS domain {}", domain))};
}

}  // namespace mba::net
