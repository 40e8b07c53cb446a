#include "planner/robot_problem.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace mba::planner {
namespace {

pddl::Atom atom(std::string name, std::vector<std::string> args) {
  return pddl::Atom{std::move(name), std::move(args)};
}

pddl::Expression fluent(std::string name, std::vector<std::string> args = {}) {
  return pddl::Expression{.kind = pddl::ExprKind::Fluent, .fluent = atom(std::move(name), std::move(args))};
}

pddl::Expression number(double v) { return pddl::Expression{.kind = pddl::ExprKind::Number, .value = v}; }

}  // namespace

pddl::Problem make_robot_problem(const pddl::Domain& domain, const RobotWorld& world, const RobotNow& now,
                                 const RobotGoals& goals) {
  const auto check = [&](const std::string& place, const std::string& what) {
    if (std::ranges::find(world.waypoints, place) == world.waypoints.end())
      throw std::invalid_argument(fmt::format("{} '{}' is not a waypoint of the world model", what, place));
  };
  check(now.at, "the robot's position");
  if (world.distances.size() != world.waypoints.size())
    throw std::invalid_argument("the distance table does not match the waypoints");

  pddl::Problem p;
  p.name = "mba-now";
  p.domain_name = domain.name;
  p.objects.push_back({"r", "robot"});
  for (const auto& w : world.waypoints) p.objects.push_back({w, "waypoint"});
  for (const auto& d : goals.deliveries) p.objects.push_back({d.name, "message"});
  for (const auto& g : goals.guards) p.objects.push_back({g.name, "guard"});

  p.init.push_back(atom("at", {"r", now.at}));
  p.init.push_back(atom("idle", {"r"}));
  if (!now.carrying) p.init.push_back(atom("free", {"r"}));
  for (const auto& d : goals.deliveries) {
    check(d.from, "delivery " + d.name + "'s source");
    check(d.to, "delivery " + d.name + "'s destination");
    if (now.carrying == d.name) {
      p.init.push_back(atom("carrying", {"r", d.name}));
    } else {
      p.init.push_back(atom("message-at", {d.name, d.from}));
    }
    p.init.push_back(atom("message-for", {d.name, d.to}));
    p.goal.children.push_back(pddl::Condition{.kind = pddl::ConditionKind::Atom, .atom = atom("delivered", {d.name})});
  }
  for (const auto& g : goals.guards) {
    check(g.place, "guard " + g.name + "'s place");
    p.init.push_back(atom("guard-at", {g.name, g.place}));
    const bool under_way = now.guarding == g.name;
    const double closes = g.latest_end - now.time;
    const double opens = under_way ? 0.0 : g.start - now.time;
    const double duration = under_way ? std::max(0.1, closes - 0.05) : g.duration;
    p.init_values.push_back({atom("guard-duration", {g.name}), duration});
    if (closes > 0.0) {
      if (opens <= 0.0) {
        p.init.push_back(atom("guard-open", {g.name}));
      } else {
        p.timed_literals.push_back({opens, atom("guard-open", {g.name}), true});
      }
      p.timed_literals.push_back({closes, atom("guard-open", {g.name}), false});
    }
    p.goal.children.push_back(pddl::Condition{.kind = pddl::ConditionKind::Atom, .atom = atom("guarded", {g.name})});
  }
  for (std::size_t i = 0; i < world.waypoints.size(); ++i)
    for (std::size_t j = 0; j < world.waypoints.size(); ++j)
      if (i != j)
        p.init_values.push_back({atom("distance", {world.waypoints[i], world.waypoints[j]}), world.distances[i][j]});
  p.init_values.push_back({atom("speed", {"r"}), world.speed});
  p.init_values.push_back({atom("message-time", {}), world.message_time});
  p.init_values.push_back({atom("travelled", {}), 0.0});
  p.metric = pddl::Metric{
      true, pddl::Expression{
                .kind = pddl::ExprKind::Add,
                .operands = {pddl::Expression{.kind = pddl::ExprKind::TotalTime},
                             pddl::Expression{.kind = pddl::ExprKind::Mul,
                                              .operands = {number(world.distance_weight), fluent("travelled")}}}}};
  return p;
}

}  // namespace mba::planner
