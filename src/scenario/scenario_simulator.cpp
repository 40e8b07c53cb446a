#include "scenario/scenario_simulator.hpp"

namespace mba {

namespace {

LaserScan to_scan(const sim::LaserReading& r) {
  return {r.stamp, r.angle_min, r.angle_increment, r.range_max, r.ranges};
}

Vec2 start_of(const ScenarioSpec& spec, const nav::WaypointMap& places) {
  if (spec.start == nav::kDockName) return places.dock.position;
  return places.at(spec.start).position;
}

}  // namespace

sim::Simulator make_simulator(const ScenarioSpec& spec, const nav::WaypointMap& places, std::uint64_t seed) {
  sim::SimulatorConfig c;
  c.step = kSimStep;
  c.seed = seed;
  c.robot.radius = kRobotRadius;
  c.robot.max_linear = spec.max_speed;
  c.laser.range_sigma = spec.laser_noise;
  c.laser.dropout = spec.laser_dropout;
  c.odometry = {spec.odometry_noise, spec.odometry_noise, 0.0};
  c.battery.initial = spec.battery;
  c.battery.capacity_wh = spec.battery_wh;
  c.battery.idle_w = spec.standing_w;
  c.battery.motion_w = spec.driving_w;
  c.battery.charge_w = spec.charging_w;
  c.dock = places.dock;
  c.battery.dock_radius = places.dock_place().radius;  // as the world model has it
  return sim::Simulator{
      sim::World{places.map.grid, spec.people, spec.doors}, c, {start_of(spec, places), spec.start_yaw}};
}

Percepts sense(sim::Simulator& simulator, TimePoint now) {
  Percepts p;
  p.stamp = now;
  p.odometry = simulator.odometry();
  p.velocity = {simulator.robot().linear(), simulator.robot().angular()};
  p.laser = to_scan(simulator.scan());
  p.battery = simulator.battery();
  p.bumper = simulator.bumper();
  p.docked = simulator.charging();
  return p;
}

}  // namespace mba
