#include "core/sources.hpp"

#include <fmt/format.h>
#include <limits>
#include <stdexcept>

namespace mba {

std::string_view to_string(SourceKind kind) { return kind == SourceKind::Rational ? "rational" : "instinctual"; }

SourceId SourceRegistry::add(SourceInfo info) {
  for (const auto& s : sources_) {
    if (s.name == info.name) throw std::invalid_argument(fmt::format("source '{}' is already registered", info.name));
    if (s.abbreviation == info.abbreviation) {
      throw std::invalid_argument(
          fmt::format("source '{}': abbreviation '{}' is already used by '{}'", info.name, info.abbreviation, s.name));
    }
  }
  if (sources_.size() >= std::numeric_limits<std::uint16_t>::max()) throw std::length_error("too many sources");
  sources_.push_back(std::move(info));
  return SourceId{static_cast<std::uint16_t>(sources_.size() - 1)};
}

const SourceInfo& SourceRegistry::info(SourceId id) const {
  if (id.index >= sources_.size()) throw std::out_of_range(fmt::format("no source with index {}", id.index));
  return sources_[id.index];
}

std::optional<SourceId> SourceRegistry::find(std::string_view name) const {
  for (std::size_t i = 0; i < sources_.size(); ++i) {
    if (sources_[i].name == name) return SourceId{static_cast<std::uint16_t>(i)};
  }
  return std::nullopt;
}

}  // namespace mba
