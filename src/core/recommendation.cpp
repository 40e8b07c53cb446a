#include "core/recommendation.hpp"

namespace mba {

std::string_view to_string(Recommendation r) {
  switch (r) {
    case Recommendation::Discourage: return "-1";
    case Recommendation::Neutral: return "0";
    case Recommendation::Recommend: return "+1";
  }
  return "?";
}

}  // namespace mba
