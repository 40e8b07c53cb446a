#pragma once

#include "nav/occupancy_grid.hpp"
#include "viz/canvas.hpp"
#include "viz/run_record.hpp"

namespace mba::viz {

struct Size {
  double width = 0.0;
  double height = 0.0;
};

// The map with the robot's path coloured by the behavior in control, the
// people's paths, collisions, waypoints, Guard areas and delivery points,
// and a legend.
[[nodiscard]] Size map_picture_size(const nav::OccupancyGrid& map);
void draw_map_picture(const RunRecord& run, const nav::OccupancyGrid& map, Canvas& canvas);

// The paper's tables as a picture: a lane per task (of the types traces
// show), when it was in the workspace, selected, carried out and in control;
// planner switches and calls as marks; time in mm:ss.
[[nodiscard]] Size timeline_size(const RunRecord& run);
void draw_timeline(const RunRecord& run, Canvas& canvas);

}  // namespace mba::viz
