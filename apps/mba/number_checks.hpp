#pragma once

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <charconv>
#include <cmath>
#include <string>

namespace mba::cli {

// A number option that must be finite and within [min, max]. CLI11's
// PositiveNumber takes 1e308 and nan, which then wrap when turned into
// milliseconds; this names the bounds instead.
inline CLI::Validator finite_between(double min, double max) {
  return CLI::Validator(
      [min, max](std::string& text) -> std::string {
        double value = 0.0;
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (error == std::errc{} && end == text.data() + text.size() && std::isfinite(value) && value >= min &&
            value <= max)
          return {};
        return fmt::format("expected a number from {:g} to {:g}, got '{}'", min, max, text);
      },
      fmt::format("NUMBER in [{:g}, {:g}]", min, max));
}

}  // namespace mba::cli
