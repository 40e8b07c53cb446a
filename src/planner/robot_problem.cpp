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

// A Guard's period, when the robot must be there: its window less the
// early start it is allowed.
double period_start(const GuardGoal& g) { return g.latest_end - g.duration; }

}  // namespace

std::vector<MergedGuard> merge_overlapping_guards(const std::vector<GuardGoal>& guards) {
  std::vector<MergedGuard> out;
  std::vector<bool> taken(guards.size(), false);
  for (std::size_t i = 0; i < guards.size(); ++i) {
    if (taken[i]) continue;
    taken[i] = true;
    MergedGuard m{guards[i], {guards[i].name}};
    // Grow the union until no other Guard at the place overlaps it: a chain
    // of overlaps joins Guards that do not overlap each other directly.
    for (bool grew = true; grew;) {
      grew = false;
      for (std::size_t j = 0; j < guards.size(); ++j) {
        const GuardGoal& g = guards[j];
        if (taken[j] || g.place != m.guard.place) continue;
        const double from = period_start(m.guard);
        if (!(period_start(g) < m.guard.latest_end && from < g.latest_end)) continue;
        taken[j] = true;
        grew = true;
        m.members.push_back(g.name);
        const double start = std::min(from, period_start(g));
        const double early = std::max(from - m.guard.start, period_start(g) - g.start);
        m.guard.latest_end = std::max(m.guard.latest_end, g.latest_end);
        m.guard.duration = m.guard.latest_end - start;
        m.guard.start = start - early;
      }
    }
    out.push_back(std::move(m));
  }
  return out;
}

pddl::Problem make_robot_problem(const pddl::Domain& domain, const RobotWorld& world, const RobotNow& now,
                                 const RobotGoals& goals) {
  const auto check = [&](const std::string& place, const std::string& what) {
    if (std::ranges::find(world.waypoints, place) == world.waypoints.end())
      throw std::invalid_argument(fmt::format("{} '{}' is not a waypoint of the world model", what, place));
  };
  if (world.distances.size() != world.waypoints.size())
    throw std::invalid_argument("the distance table does not match the waypoints");
  if (now.pose) {
    if (std::ranges::find(world.waypoints, now.pose->name) != world.waypoints.end())
      throw std::invalid_argument(fmt::format("the robot's pose place '{}' has a waypoint's name", now.pose->name));
    if (now.pose->distances.size() != world.waypoints.size())
      throw std::invalid_argument("the distances from the robot's pose do not match the waypoints");
    if (now.at != now.pose->name)
      throw std::invalid_argument(
          fmt::format("the robot is at '{}', not at its pose place '{}'", now.at, now.pose->name));
  } else {
    check(now.at, "the robot's position");
  }
  // A message on board whose delivery is no longer a goal (it was cancelled)
  // does not hold the robot: it is free for the others.
  const bool carrying = now.carrying && std::ranges::any_of(goals.deliveries, [&](const DeliveryGoal& d) {
                          return d.name == *now.carrying;
                        });
  const auto guards = merge_overlapping_guards(goals.guards);

  pddl::Problem p;
  p.name = "mba-now";
  p.domain_name = domain.name;
  p.objects.push_back({"r", "robot"});
  for (const auto& w : world.waypoints) p.objects.push_back({w, "waypoint"});
  if (now.pose) p.objects.push_back({now.pose->name, "waypoint"});
  for (const auto& d : goals.deliveries) p.objects.push_back({d.name, "message"});
  for (const auto& g : guards) p.objects.push_back({g.guard.name, "guard"});

  p.init.push_back(atom("at", {"r", now.at}));
  p.init.push_back(atom("idle", {"r"}));
  if (!carrying) p.init.push_back(atom("free", {"r"}));
  for (const auto& d : goals.deliveries) {
    check(d.from, "delivery " + d.name + "'s source");
    check(d.to, "delivery " + d.name + "'s destination");
    if (carrying && now.carrying == d.name) {
      p.init.push_back(atom("carrying", {"r", d.name}));
    } else {
      p.init.push_back(atom("message-at", {d.name, d.from}));
    }
    p.init.push_back(atom("message-for", {d.name, d.to}));
    p.goal.children.push_back(pddl::Condition{.kind = pddl::ConditionKind::Atom, .atom = atom("delivered", {d.name})});
  }
  for (const auto& [g, members] : guards) {
    check(g.place, "guard " + g.name + "'s place");
    p.init.push_back(atom("guard-at", {g.name, g.place}));
    const bool under_way = now.guarding && std::ranges::find(members, *now.guarding) != members.end();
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
  if (now.pose) {
    // Both ways, so that every move has its duration; going back to where
    // the robot stood never pays, and the planner finds that out.
    for (std::size_t i = 0; i < world.waypoints.size(); ++i) {
      const double d = now.pose->distances[i];
      p.init_values.push_back({atom("distance", {now.pose->name, world.waypoints[i]}), d});
      p.init_values.push_back({atom("distance", {world.waypoints[i], now.pose->name}), d});
    }
  }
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
