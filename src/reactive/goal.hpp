#pragma once

#include <optional>
#include <string>
#include <vector>

#include "pddl/model.hpp"

namespace mba::reactive {

// A literal that changes at a mission time (seconds): a window opening or
// closing. The problem made at time t holds those due by t in its initial
// state and the others as timed initial literals, t subtracted.
struct TimedFact {
  double at = 0.0;
  pddl::Atom atom;
  bool holds = true;
};

// What the state or a goal puts in a planning problem, in mission time.
struct ProblemPart {
  std::vector<pddl::TypedName> objects;
  std::vector<pddl::Atom> facts;
  // Facts of the state that do not hold while this goal is under way (the
  // robot carrying its message is not free).
  std::vector<pddl::Atom> retracted;
  std::vector<pddl::FluentValue> fluents;
  // Amounts added to the fluents of the state (and of the other parts):
  // each message on board adds one to what the robot carries.
  std::vector<pddl::FluentValue> adds;
  std::vector<TimedFact> timed;
  std::vector<pddl::Atom> goal;  // all of them: what achieved means
};

// One goal G of Algorithm 1: a high-level task, as what it adds to the
// problem. `id` is its object's name there.
struct Goal {
  std::string id;
  double priority = 1.0;
  // The latest it can be done by (mission seconds), when it has a window:
  // such a goal may be given up when no plan meets it. A goal without one
  // can always wait, and is never given up.
  std::optional<double> deadline;
  ProblemPart part;
  // A goal that stands for several, met together by one course of action
  // (Guards at one place whose periods overlap, kept by one stay): the
  // goals it combines, each of which can be kept alone when the whole
  // cannot. Empty for a goal of its own.
  std::vector<Goal> members;
};

// The state S, as the planner takes it: the world (places, distances), what
// holds of the robot now, and how plans are judged.
struct State {
  double time = 0.0;  // mission seconds: the plan's time zero
  ProblemPart world;
  std::optional<pddl::Metric> metric;
  // The fluents that differ at the robot's top speed (its speed), and at its
  // other limits the application declares (the battery down to Survive's
  // floor): a goal is set aside only when not even that plan reaches it.
  // Empty: no faster speed, no limit.
  std::vector<pddl::FluentValue> at_top_speed;
  // Goals a plan takes on only where they end it no later, in time the
  // robot would spend waiting anyway (a charge before a talk): never a
  // reason to set a goal aside or to end later.
  std::vector<Goal> spare_time;
};

// The problem of reaching `goals` from `state`, at the average speed or the
// top one. Duplicate objects and facts are written once.
[[nodiscard]] pddl::Problem make_problem(const pddl::Domain& domain, const State& state, const std::vector<Goal>& goals,
                                         bool at_top_speed = false);

}  // namespace mba::reactive
