// Application expressions ("{start} + {duration} - {guard_early}"): any text
// is read, and what reads is worked out, with nothing thrown but the
// parser's invalid_argument and an unknown name's out_of_range.
#include <optional>
#include <stdexcept>
#include <string_view>

#include "application/expression.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text{reinterpret_cast<const char*>(data), size};
  try {
    const mba::app::Expression e = mba::app::Expression::parse(text);
    const auto value = [](std::string_view name) -> std::optional<double> {
      if (name == "unknown") return std::nullopt;
      return static_cast<double>(name.size());
    };
    (void)e.evaluate(value);
  } catch (const std::invalid_argument&) {
  } catch (const std::out_of_range&) {
  }
  return 0;
}
