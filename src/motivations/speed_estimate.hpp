#pragma once

#include <optional>
#include <string>

namespace mba {

// The speed the robot really makes along the planner's legs: the metres a
// plan counted for each move it finished, over the seconds the move took
// (turns, slowing at waypoints and people in the way included). Plans made
// with the configured average alone are as pessimistic or as optimistic as
// that guess, on every map: a robot that drives faster than the guess
// waits at its Guards and refuses a pick-up on the way that it had time
// for. Nothing until enough has been driven to tell.
class SpeedEstimate {
 public:
  // A move of the plan under way, `key` naming it (a replanned move is a
  // new one, measured from where the robot was then), begun at `seconds`,
  // `metres` long in the plan.
  void moving(const std::string& key, double seconds, double metres);
  // The move under way ended with the robot at its place.
  void arrived(double seconds);
  // The robot's metres a second over the moves measured.
  [[nodiscard]] std::optional<double> speed() const;
  [[nodiscard]] double metres_measured() const { return metres_; }

  static constexpr double kMinMetres = 20.0;  // driven before the figure counts
  static constexpr double kMinLeg = 3.0;      // metres: shorter legs tell nothing

 private:
  struct Leg {
    std::string key;
    double began;
    double metres;
  };
  std::optional<Leg> leg_;
  double metres_ = 0.0;
  double seconds_ = 0.0;
};

}  // namespace mba
