#pragma once

#include <compare>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mba {

// The paper's two classes of motivational source. Rational sources win
// conflicts with instinctual ones (see docs/SELECTION.md).
enum class SourceKind { Instinctual, Rational };

[[nodiscard]] std::string_view to_string(SourceKind kind);

struct SourceId {
  std::uint16_t index = 0;
  friend auto operator<=>(SourceId, SourceId) = default;
};

struct SourceInfo {
  std::string name;          // "Select Task"
  std::string abbreviation;  // "ST", as the trace prints it
  SourceKind kind = SourceKind::Instinctual;
};

// Every source of influence of a run: motivations, and any other module
// (a user interface, a test) that submits tasks or recommendations.
class SourceRegistry {
 public:
  // Throws std::invalid_argument on a duplicate name or abbreviation.
  SourceId add(SourceInfo info);
  [[nodiscard]] const SourceInfo& info(SourceId id) const;
  [[nodiscard]] std::optional<SourceId> find(std::string_view name) const;
  [[nodiscard]] std::size_t size() const { return sources_.size(); }

 private:
  std::vector<SourceInfo> sources_;
};

}  // namespace mba
