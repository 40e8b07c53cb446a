#pragma once

#include <dds/dds.h>

#include <stdexcept>
#include <string_view>

namespace mba::net {

// A Cyclone DDS call that failed: what MBA was doing, and Cyclone's own words
// for its return code ("Precondition Not Met", "Bad Parameter" ...).
class DdsError : public std::runtime_error {
 public:
  DdsError(std::string_view doing, dds_return_t code);
  [[nodiscard]] dds_return_t code() const { return code_; }

 private:
  dds_return_t code_;
};

// Cyclone returns entities and counts as non-negative numbers and failures
// as negative codes: passes the former through, throws DdsError on the latter.
dds_return_t check(dds_return_t result, std::string_view doing);

}  // namespace mba::net
