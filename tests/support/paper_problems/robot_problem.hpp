#pragma once

#include <optional>
#include <string>
#include <vector>

#include "pddl/model.hpp"
#include "reactive/goal.hpp"

namespace mba::paper {

// The planner's world model of the paper: waypoints, the shortest-path
// distance between every pair (metres), the robot's average speed.
struct RobotWorld {
  std::vector<std::string> waypoints;
  std::vector<std::vector<double>> distances;  // [from][to], in the order of `waypoints`
  double speed = 0.5;                          // m/s
  double message_time = 2.0;                   // s to get or give a message once there
  double distance_weight = 0.001;              // the metric's secondary term, per metre
  // Messages on board at once: one, as robot_optimum.hpp's exact optimum
  // assumes (the applications carry more).
  double capacity = 1.0;
};

// The robot away from every waypoint (on its way, pushed aside, wandering):
// its pose as a place of its own, with the length of the path from it to
// each waypoint, so that a plan made now starts with the move from where the
// robot really is, and a move under way keeps its progress.
struct PoseAsPlace {
  std::string name = "here";
  std::vector<double> distances;  // metres to each waypoint, in the world's order
};

// The robot now: where it is (a waypoint it is at, or its pose as a place)
// and the time, in seconds of the mission clock.
struct RobotNow {
  std::string at;  // a waypoint, or `pose->name`
  double time = 0.0;
  std::optional<std::string> carrying;  // the delivery whose message it has
  // The Guard under way, the robot at its place: it holds the robot until
  // the Guard's latest end, whatever its start said.
  std::optional<std::string> guarding;
  std::optional<PoseAsPlace> pose;  // when the robot is at no waypoint
};

struct DeliveryGoal {
  std::string name;  // e.g. "m1"
  std::string from;
  std::string to;
};

// A Guard at `place` that must start no earlier than `start` and end no
// later than `latest_end` (absolute mission times), lasting `duration`.
struct GuardGoal {
  std::string name;  // e.g. "g1"
  std::string place;
  double start = 0.0;
  double duration = 0.0;
  double latest_end = 0.0;
};

struct RobotGoals {
  std::vector<DeliveryGoal> deliveries;
  std::vector<GuardGoal> guards;
};

// The problem for domains/mba/domain.pddl. Every absolute time is re-based to
// `now`: planning at 10:00 for a window that opens at 26:29 gives a timed
// literal at 989 s. A window already open is open in the initial state; one
// already closed never opens, and the problem is unsolvable, as it should be.
// Guards at one place whose periods overlap become one guard object (the
// first one's name) over the union of their periods: the robot standing
// there keeps them all, which one-at-a-time guarding could not express. A
// message carried that no delivery goal names is left aside: the robot is
// free for the others. Throws std::invalid_argument on a waypoint that is
// not in the world, or a pose place whose name a waypoint has.
// The Guards as the problem holds them: overlapping ones at one place as
// one, named after the first, which `members` lists with the others.
struct MergedGuard {
  GuardGoal guard;
  std::vector<std::string> members;
};
[[nodiscard]] std::vector<MergedGuard> merge_overlapping_guards(const std::vector<GuardGoal>& guards);

pddl::Problem make_robot_problem(const pddl::Domain& domain, const RobotWorld& world, const RobotNow& now,
                                 const RobotGoals& goals);

// The same as the reactive engine takes it: the state (with the world's
// speed, and `top_speed` where faster), and the goals, deliveries first
// (priority 1) then Guards (priority 10), merged as above. Throws as above.
[[nodiscard]] reactive::State state_of(const RobotWorld& world, const RobotNow& now,
                                       std::optional<double> top_speed = {});
[[nodiscard]] std::vector<reactive::Goal> goals_of(const RobotWorld& world, const RobotNow& now,
                                                   const RobotGoals& goals);

}  // namespace mba::paper
