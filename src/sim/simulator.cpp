#include "sim/simulator.hpp"

#include <cmath>
#include <stdexcept>

namespace mba::sim {

Simulator::Simulator(World world, SimulatorConfig config, Pose2 start)
    : world_(std::move(world)),
      config_(config),
      robot_(start, config.robot),
      laser_(config.laser),
      odometry_(start, config.odometry),
      battery_(config.battery),
      rng_(config.seed) {
  if (config.step <= Duration::zero()) throw std::invalid_argument("Simulator: step must be positive");
}

void Simulator::step() {
  if (battery_.level() <= 0.0) robot_.command(0.0, 0.0);  // flat: the motors stop
  robot_.step(world_, config_.step, now_);
  now_ += config_.step;
  odometry_.integrate(robot_.last_motion(), rng_);
  const double speed = config_.robot.max_linear > 0.0 ? std::abs(robot_.linear()) / config_.robot.max_linear : 0.0;
  const bool at_dock = distance(robot_.pose().position, config_.dock.position) <= config_.battery.dock_radius;
  battery_.step(to_seconds(config_.step), speed, at_dock);
}

void Simulator::run_until(TimePoint until) {
  while (now_ < until) step();
}

LaserReading Simulator::scan() { return laser_.scan(world_, robot_.pose(), now_, rng_); }

}  // namespace mba::sim
