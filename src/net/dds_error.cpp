#include "net/dds_error.hpp"

#include <fmt/format.h>

namespace mba::net {

DdsError::DdsError(std::string_view doing, dds_return_t code)
    : std::runtime_error(fmt::format("{}: {}", doing, dds_strretcode(code))), code_(code) {}

dds_return_t check(dds_return_t result, std::string_view doing) {
  if (result < 0) throw DdsError(doing, result);
  return result;
}

}  // namespace mba::net
