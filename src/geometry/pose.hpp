#pragma once

#include "geometry/vec2.hpp"

namespace mba {

// A position and heading in a planar frame (metres, radians,
// counter-clockwise from the x axis).
struct Pose2 {
  Vec2 position;
  double theta = 0.0;

  friend constexpr bool operator==(const Pose2&, const Pose2&) = default;

  // This pose composed with a displacement expressed in this pose's frame.
  [[nodiscard]] Pose2 compose(const Pose2& local) const;
  // The displacement that takes this pose to `other`, in this pose's frame.
  [[nodiscard]] Pose2 between(const Pose2& other) const;
  // A point given in this pose's frame, expressed in the parent frame.
  [[nodiscard]] Vec2 transform(Vec2 local) const;
};

}  // namespace mba
