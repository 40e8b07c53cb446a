#include "paper_problems/robot_problem.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace mba::paper {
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

namespace {

void check_world(const RobotWorld& world, const RobotNow& now) {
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
  } else if (std::ranges::find(world.waypoints, now.at) == world.waypoints.end()) {
    throw std::invalid_argument(fmt::format("the robot's position '{}' is not a waypoint of the world model", now.at));
  }
}

}  // namespace

reactive::State state_of(const RobotWorld& world, const RobotNow& now, std::optional<double> top_speed) {
  check_world(world, now);
  reactive::State s;
  s.time = now.time;
  reactive::ProblemPart& w = s.world;
  w.objects.push_back({"r", "robot"});
  for (const auto& p : world.waypoints) w.objects.push_back({p, "waypoint"});
  if (now.pose) w.objects.push_back({now.pose->name, "waypoint"});
  w.facts = {atom("at", {"r", now.at}), atom("idle", {"r"})};
  for (std::size_t i = 0; i < world.waypoints.size(); ++i)
    for (std::size_t j = 0; j < world.waypoints.size(); ++j)
      if (i != j)
        w.fluents.push_back({atom("distance", {world.waypoints[i], world.waypoints[j]}), world.distances[i][j]});
  if (now.pose) {
    // Both ways, so that every move has its duration; going back to where
    // the robot stood never pays, and the planner finds that out.
    for (std::size_t i = 0; i < world.waypoints.size(); ++i) {
      const double d = now.pose->distances[i];
      w.fluents.push_back({atom("distance", {now.pose->name, world.waypoints[i]}), d});
      w.fluents.push_back({atom("distance", {world.waypoints[i], now.pose->name}), d});
    }
  }
  w.fluents.push_back({atom("speed", {"r"}), world.speed});
  w.fluents.push_back({atom("message-time", {}), world.message_time});
  w.fluents.push_back({atom("carried", {"r"}), 0.0});
  w.fluents.push_back({atom("capacity", {"r"}), world.capacity});
  w.fluents.push_back({atom("travelled", {}), 0.0});
  if (top_speed && *top_speed > world.speed) s.at_top_speed.push_back({atom("speed", {"r"}), *top_speed});
  s.metric = pddl::Metric{
      true, pddl::Expression{
                .kind = pddl::ExprKind::Add,
                .operands = {pddl::Expression{.kind = pddl::ExprKind::TotalTime},
                             pddl::Expression{.kind = pddl::ExprKind::Mul,
                                              .operands = {number(world.distance_weight), fluent("travelled")}}}}};
  return s;
}

std::vector<reactive::Goal> goals_of(const RobotWorld& world, const RobotNow& now, const RobotGoals& goals) {
  const auto check = [&](const std::string& place, const std::string& what) {
    if (std::ranges::find(world.waypoints, place) == world.waypoints.end())
      throw std::invalid_argument(fmt::format("{} '{}' is not a waypoint of the world model", what, place));
  };
  std::vector<reactive::Goal> out;
  for (const auto& d : goals.deliveries) {
    check(d.from, "delivery " + d.name + "'s source");
    check(d.to, "delivery " + d.name + "'s destination");
    reactive::Goal g{d.name, 1.0, std::nullopt, {}};
    g.part.objects.push_back({d.name, "message"});
    if (now.carrying == d.name) {
      g.part.facts.push_back(atom("carrying", {"r", d.name}));
      g.part.adds.push_back({atom("carried", {"r"}), 1.0});
    } else {
      g.part.facts.push_back(atom("message-at", {d.name, d.from}));
    }
    g.part.facts.push_back(atom("message-for", {d.name, d.to}));
    g.part.goal.push_back(atom("delivered", {d.name}));
    out.push_back(std::move(g));
  }
  for (const auto& [guard, members] : merge_overlapping_guards(goals.guards)) {
    check(guard.place, "guard " + guard.name + "'s place");
    reactive::Goal g{guard.name, 10.0, guard.latest_end, {}};
    g.part.objects.push_back({guard.name, "guard"});
    g.part.facts.push_back(atom("guard-at", {guard.name, guard.place}));
    const bool under_way = now.guarding && std::ranges::find(members, *now.guarding) != members.end();
    const double duration = under_way ? std::max(0.1, guard.latest_end - now.time - 0.05) : guard.duration;
    g.part.fluents.push_back({atom("guard-duration", {guard.name}), duration});
    g.part.timed.push_back({under_way ? now.time : guard.start, atom("guard-open", {guard.name}), true});
    g.part.timed.push_back({guard.latest_end, atom("guard-open", {guard.name}), false});
    g.part.goal.push_back(atom("guarded", {guard.name}));
    out.push_back(std::move(g));
  }
  return out;
}

pddl::Problem make_robot_problem(const pddl::Domain& domain, const RobotWorld& world, const RobotNow& now,
                                 const RobotGoals& goals) {
  return reactive::make_problem(domain, state_of(world, now), goals_of(world, now, goals));
}

}  // namespace mba::paper
