#include "net/fields.hpp"

#include <cstring>

namespace mba::net {

void assign(char*& field, std::string_view text) {
  dds_free(field);
  field = static_cast<char*>(dds_alloc(text.size() + 1));  // zeroed, so terminated
  if (!text.empty()) std::memcpy(field, text.data(), text.size());
}

}  // namespace mba::net
