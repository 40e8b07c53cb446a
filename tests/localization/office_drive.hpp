#pragma once

// A scripted drive through the office for localization tests: the robot
// follows planned paths between waypoints using its true pose (the test's
// driver is not under test), while the filter sees only odometry and laser.

#include <cmath>
#include <vector>

#include "geometry/angle.hpp"
#include "nav/cost_map.hpp"
#include "nav/path_smoothing.hpp"
#include "nav/waypoints.hpp"
#include "sim/simulator.hpp"

namespace mba::testing {

inline const char* office_waypoints() { return MBA_SOURCE_DIR "/maps/office.waypoints.yaml"; }

// The smoothed path through `stops`, in order.
inline std::vector<Vec2> route_through(const nav::WaypointMap& wm, const nav::CostMap& costs,
                                       const std::vector<std::string>& stops) {
  std::vector<Vec2> points;
  for (std::size_t i = 0; i + 1 < stops.size(); ++i) {
    const Vec2 a = wm.at(stops[i]).position;
    const Vec2 b = wm.at(stops[i + 1]).position;
    const auto path = nav::find_path(costs, *wm.map.grid.cell_of(a), *wm.map.grid.cell_of(b), {.wall_penalty = 2.0});
    for (const Pose2& p : nav::smooth_path(costs, *path)) points.push_back(p.position);
  }
  return points;
}

// Pure pursuit on the true pose; returns false when the route is done.
class RouteFollower {
 public:
  explicit RouteFollower(std::vector<Vec2> route) : route_(std::move(route)) {}
  bool drive(sim::Simulator& sim) {
    const Pose2& pose = sim.true_pose();
    while (next_ < route_.size() && distance(pose.position, route_[next_]) < 0.4) ++next_;
    if (next_ >= route_.size()) {
      sim.command(0.0, 0.0);
      return false;
    }
    const Vec2 to = route_[next_] - pose.position;
    const double turn = angle_difference(std::atan2(to.y, to.x), pose.theta);
    sim.command(std::abs(turn) < 0.6 ? 0.5 : 0.05, std::clamp(2.0 * turn, -1.2, 1.2));
    return true;
  }

 private:
  std::vector<Vec2> route_;
  std::size_t next_ = 0;
};

}  // namespace mba::testing
