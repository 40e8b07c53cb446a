#pragma once

#include <vector>

#include "nav/cost_map.hpp"
#include "nav/grid_search.hpp"

namespace mba::nav {

// Whether the robot's centre can move straight from a to b: every cell the
// segment crosses is traversable, at a cost no higher than `max_cost`.
[[nodiscard]] bool line_of_sight(const CostMap& map, Vec2 a, Vec2 b, float max_cost = 1.0F);

// A grid path as poses in the map frame, with the corners cut wherever
// there is line of sight (string pulling); each pose heads to the next, the
// last keeps the heading of the final segment. A `max_cost` below 1 keeps
// the shortcuts that much clear of walls (the grid path, found with a wall
// penalty, keeps to the middle of doors and corridors; shortcuts would
// otherwise graze the inflation's edge).
[[nodiscard]] std::vector<Pose2> smooth_path(const CostMap& map, const GridPath& path, float max_cost = 1.0F);

[[nodiscard]] double path_length(const std::vector<Pose2>& poses);

}  // namespace mba::nav
