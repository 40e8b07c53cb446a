#include "net/message.hpp"

namespace mba::net {

std::string ros_type_name(std::string_view dds_type_name) {
  // <pkg>::msg::dds_::<Type>_
  constexpr std::string_view middle = "::msg::dds_::";
  const auto at = dds_type_name.find(middle);
  if (at == std::string_view::npos || dds_type_name.size() <= at + middle.size() + 1 || dds_type_name.back() != '_')
    return std::string{dds_type_name};
  const std::string_view package = dds_type_name.substr(0, at);
  std::string_view type = dds_type_name.substr(at + middle.size());
  type.remove_suffix(1);
  return std::string{package} + "/msg/" + std::string{type};
}

}  // namespace mba::net
