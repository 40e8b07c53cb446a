// The built-in planner on domains other than the robot's: several agents,
// dead ends, a proof that no plan exists. Every makespan here is worked out
// by hand in the comment beside it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "pddl/ground_task.hpp"
#include "pddl/parser.hpp"
#include "pddl/validator.hpp"
#include "planner/builtin_planner.hpp"
#include "planner/search_phases.hpp"

namespace mba::planner {
namespace {

using namespace std::chrono_literals;

// The search's separation between dependent happenings.
const double kEpsilon = SearchOptions{}.epsilon;

PlanResult solve(const pddl::Domain& d, const pddl::Problem& p, const std::string& phases = "",
                 std::size_t max_expansions = 0, bool anytime = false) {
  SearchOptions options;
  if (!phases.empty()) options.phases = parse_search_phases(phases);
  BuiltinPlanner planner(options);
  PlanRequest request{&d, &p, 10000ms, anytime};
  request.max_expansions = max_expansions;
  return planner.plan(request, std::stop_token{});
}

const char* kHaulDomain = R"(
(define (domain haul) (:requirements :typing :durative-actions)
  (:types truck package place)
  (:predicates (at ?t - truck ?p - place) (lies ?k - package ?p - place) (in ?k - package ?t - truck)
               (road ?a ?b - place))
  (:durative-action drive :parameters (?t - truck ?a ?b - place) :duration (= ?duration 10)
    :condition (and (at start (at ?t ?a)) (at start (road ?a ?b)))
    :effect (and (at start (not (at ?t ?a))) (at end (at ?t ?b))))
  (:durative-action load :parameters (?k - package ?t - truck ?p - place) :duration (= ?duration 1)
    :condition (and (at start (lies ?k ?p)) (over all (at ?t ?p)))
    :effect (and (at start (not (lies ?k ?p))) (at end (in ?k ?t))))
  (:durative-action unload :parameters (?k - package ?t - truck ?p - place) :duration (= ?duration 1)
    :condition (and (at start (in ?k ?t)) (over all (at ?t ?p)))
    :effect (and (at start (not (in ?k ?t))) (at end (lies ?k ?p)))))
)";

// `trucks` trucks, each with a package of its own to take from a_i to b_i.
std::string haul_problem(int trucks) {
  std::string objects;
  std::string init;
  std::string goal;
  for (int i = 0; i < trucks; ++i) {
    objects += fmt::format(" t{0} - truck k{0} - package a{0} b{0} - place", i);
    init += fmt::format(" (at t{0} a{0}) (lies k{0} a{0}) (road a{0} b{0})", i);
    goal += fmt::format(" (lies k{0} b{0})", i);
  }
  return fmt::format("(define (problem h) (:domain haul) (:objects{}) (:init{}) (:goal (and{})))", objects, init, goal);
}

// Each truck loads (1 s), drives once the load has ended, and unloads on
// arrival. The drive may start at the very instant the load ends (the
// load's end reads nothing the drive's start deletes, and its over-all
// condition holds on the open interval), or epsilon after, as the search
// starts it; the unload must come epsilon after the arrival whose fact its
// over-all condition reads. So a truck takes 12 + epsilon at best and 12 +
// 2 epsilon as searched. The trucks do not depend on each other, so the
// best plan runs them side by side: within those bounds, however many
// there are. Doing one truck at a time would take 12 per truck.
TEST(GeneralSearch, AgentsThatDoNotDependOnEachOtherWorkAtOnce) {
  const auto domain = pddl::parse_domain(kHaulDomain, "haul.pddl");
  const auto problem = pddl::parse_problem(haul_problem(4), "h.pddl", domain);
  const auto r = solve(domain, problem);
  ASSERT_TRUE(r.has_plan()) << r.message;
  EXPECT_EQ(r.plan->steps.size(), 12U);
  EXPECT_GE(r.makespan, 12.0 + kEpsilon - 1e-6);
  EXPECT_LE(r.makespan, 12.0 + 2 * kEpsilon + 1e-6);
  const auto check = pddl::validate(pddl::ground(domain, problem), *r.plan);
  EXPECT_TRUE(check.valid) << check.describe();
}

const char* kBridgeDomain = R"(
(define (domain bridge) (:requirements :typing :durative-actions)
  (:types flag)
  (:predicates (bridge) (crossed) (warm) (waved ?f - flag))
  (:durative-action burn :parameters () :duration (= ?duration 1)
    :condition (at start (bridge))
    :effect (and (at start (not (bridge))) (at end (warm))))
  (:durative-action cross :parameters () :duration (= ?duration 2)
    :condition (and (at start (bridge)) (at start (warm)))
    :effect (at end (crossed)))
  (:durative-action wave :parameters (?f - flag) :duration (= ?duration 1)
    :condition (at start (warm))
    :effect (at end (waved ?f))))
)";

// Crossing needs the warmth of the burning bridge, and the bridge itself:
// no plan. Ignoring deletions it looks possible (burn, then cross), so
// the root is expanded; but once the bridge burns, nothing can cross, which
// the relaxation sees in that very state. Without that, the search would go
// on through the 2^8 ways of waving the flags before giving up. Each phase
// of the race to a first plan expands the root and nothing else (hill
// climbing twice: by helpful actions, then by all); the search by time
// then has searched its whole space.
TEST(GeneralSearch, ADeadEndIsSeenAtOnce) {
  const auto domain = pddl::parse_domain(kBridgeDomain, "bridge.pddl");
  const auto problem = pddl::parse_problem(
      "(define (problem b) (:domain bridge) (:objects f1 f2 f3 f4 f5 f6 f7 f8 - flag) (:init (bridge)) "
      "(:goal (crossed)))",
      "b.pddl", domain);
  const auto r = solve(domain, problem);
  EXPECT_EQ(r.status, PlanStatus::Unsolvable) << r.message;
  EXPECT_EQ(r.statistics.expanded, 5U);
}

const char* kTokenDomain = R"(
(define (domain token) (:requirements :typing :durative-actions)
  (:types job token)
  (:predicates (free ?k - token) (done ?j - job))
  (:durative-action work :parameters (?j - job ?k - token) :duration (= ?duration 1)
    :condition (at start (free ?k)) :effect (and (at start (not (free ?k))) (at end (done ?j)))))
)";

// Three jobs, two tokens, and each job uses one up. Ignoring deletions (the
// relaxation) every job looks possible until both tokens are gone; only
// searching the states in between shows that none is a goal. The planner
// says unsolvable because it searched them all, and only then: with a
// budget too small for that, it says it found no plan.
TEST(GeneralSearch, UnsolvableOnlyWithAProof) {
  const auto domain = pddl::parse_domain(kTokenDomain, "token.pddl");
  const auto problem = pddl::parse_problem(
      "(define (problem t) (:domain token) (:objects j1 j2 j3 - job k1 k2 - token) (:init (free k1) (free k2)) "
      "(:goal (and (done j1) (done j2) (done j3))))",
      "t.pddl", domain);
  const auto proven = solve(domain, problem);
  EXPECT_EQ(proven.status, PlanStatus::Unsolvable) << proven.message;
  EXPECT_GT(proven.statistics.expanded, 1U);
  const auto cut_short = solve(domain, problem, "", 1);
  EXPECT_EQ(cut_short.status, PlanStatus::NoPlanInTime) << cut_short.message;
}

const char* kDownlinkDomain = R"(
(define (domain downlink) (:requirements :typing :durative-actions :timed-initial-literals)
  (:types image antenna)
  (:predicates (taken ?i - image) (sent ?i - image) (free ?a - antenna) (in-view ?a - antenna))
  (:durative-action take :parameters (?i - image) :duration (= ?duration 5)
    :condition (and) :effect (at end (taken ?i)))
  (:durative-action send :parameters (?i - image ?a - antenna) :duration (= ?duration 20)
    :condition (and (at start (taken ?i)) (at start (free ?a)) (over all (in-view ?a)))
    :effect (and (at start (not (free ?a))) (at end (free ?a)) (at end (sent ?i)))))
)";

// Three images to send, 20 s each, through antennas a and b that send one
// at a time and only while in view (IPC 2004 satellite with time windows).
pddl::Problem downlink_problem(const pddl::Domain& domain, double a_opens, double a_closes, double b_opens,
                               double b_closes, const std::string& more = "") {
  return pddl::parse_problem(
      fmt::format("(define (problem d) (:domain downlink) (:objects i1 i2 i3 - image a b - antenna) "
                  "(:init (free a) (free b) (at {} (in-view a)) (at {} (not (in-view a))) (at {} (in-view b)) "
                  "(at {} (not (in-view b))) {}) (:goal (and (sent i1) (sent i2) (sent i3))))",
                  a_opens, a_closes, b_opens, b_closes, more),
      "d.pddl", domain);
}

// In view 10-40 and 15-40, two antennas have 55 s for 60 s of sending.
// Ignoring that an antenna sends one image at a time, every send fits its
// window, so the relaxation alone would let the search try its orders of
// taking and sending first (and with two antennas to choose from, no send
// is the only way to its image, which the one-agent bound needs); set
// against the time the antennas are in view, the work is too much in the
// initial state already.
TEST(GeneralSearch, WorkThatDoesNotFitTheWindowsIsADeadEndAtOnce) {
  const auto domain = pddl::parse_domain(kDownlinkDomain, "downlink.pddl");
  const auto problem = downlink_problem(domain, 10, 40, 15, 40);
  const auto r = solve(domain, problem);
  EXPECT_EQ(r.status, PlanStatus::Unsolvable) << r.message;
  EXPECT_EQ(r.statistics.expanded, 0U);
}

// The same windows, but the third image arrives at 45 by a timed literal:
// only two are left to send, 40 s of work in 55 s of view. The check must
// not count work that no action needs to do: two sends, and the plan ends
// once the third image is there.
TEST(GeneralSearch, AGoalATimedLiteralGivesIsNoWorkForTheResources) {
  const auto domain = pddl::parse_domain(kDownlinkDomain, "downlink.pddl");
  const auto problem = downlink_problem(domain, 10, 40, 15, 40, "(at 45 (sent i3))");
  const auto r = solve(domain, problem);
  ASSERT_TRUE(r.has_plan()) << r.message;
  EXPECT_EQ(std::ranges::count_if(r.plan->steps, [](const pddl::PlanStep& s) { return s.action == "send"; }), 2);
  EXPECT_GE(r.makespan, 45.0 - 1e-6);
  const auto check = pddl::validate(pddl::ground(domain, problem), *r.plan);
  EXPECT_TRUE(check.valid) << check.describe();
}

// In view 10-50 and 30-50.1, two antennas have 60.1 s for 60 s: just
// enough. The first sends from 10 (epsilon after the window opens, at
// the latest) and again at once after; the second sends from 30. The last
// send ends at 50 plus at most three separations.
TEST(GeneralSearch, WorkThatJustFitsTheWindowsIsDone) {
  const auto domain = pddl::parse_domain(kDownlinkDomain, "downlink.pddl");
  const auto problem = downlink_problem(domain, 10, 50.1, 30, 50.1);
  const auto r = solve(domain, problem);
  ASSERT_TRUE(r.has_plan()) << r.message;
  EXPECT_GE(r.makespan, 50.0 - 1e-6);
  EXPECT_LE(r.makespan, 50.0 + 3 * kEpsilon + 1e-6);
  const auto check = pddl::validate(pddl::ground(domain, problem), *r.plan);
  EXPECT_TRUE(check.valid) << check.describe();
}

// Zenotravel's flights from a city to itself take 0 s (distance 0), and
// their start and end interfere (see the validator's test): the search
// must never plan one, or its plan fails VAL. Here the only way to the
// goal would be such a flight, so there is no plan, and a proof of it.
TEST(GeneralSearch, NeverPlansAStepWhoseStartAndEndInterfereInOneInstant) {
  const auto domain = pddl::parse_domain(R"((define (domain hop)
      (:requirements :durative-actions :typing)
      (:types place)
      (:predicates (at ?p - place) (flown))
      (:durative-action fly :parameters (?a ?b - place) :duration (= ?duration 0)
        :condition (at start (at ?a)) :effect (and (at start (not (at ?a))) (at end (at ?b)) (at end (flown))))))",
                                         "hop.pddl");
  const auto problem = pddl::parse_problem(
      "(define (problem h) (:domain hop) (:objects c - place) (:init (at c)) (:goal (flown)))", "h.pddl", domain);
  const auto r = solve(domain, problem);
  EXPECT_EQ(r.status, PlanStatus::Unsolvable) << r.message;
}

// Two ends 0.004 s apart, closer than the tolerance: a start that reads
// what the first one made true keeps its separation from that one too, not
// only from the second, which it does not read. a (1 s) gives p, b
// (1.004 s) gives q, c (1 s) needs p: c starts at 1 + epsilon, whatever
// happens between. (The search once started c at 1.004, and its plan did
// not validate.)
const char* kCloseEnds = R"(
(define (domain close-ends) (:requirements :durative-actions)
  (:predicates (p) (q) (r))
  (:durative-action a :parameters () :duration (= ?duration 1) :condition (and) :effect (at end (p)))
  (:durative-action b :parameters () :duration (= ?duration 1.004) :condition (and) :effect (at end (q)))
  (:durative-action c :parameters () :duration (= ?duration 1) :condition (at start (p)) :effect (at end (r))))
)";

TEST(GeneralSearch, AStartKeepsItsSeparationFromEveryEndWithinTheTolerance) {
  const auto domain = pddl::parse_domain(kCloseEnds, "close-ends.pddl");
  const auto problem =
      pddl::parse_problem("(define (problem c) (:domain close-ends) (:goal (and (q) (r))))", "c.pddl", domain);
  // A* by makespan: its first plan is the quickest. (It cannot prove that
  // within the budget: starts at every instant make many states.)
  const auto r = solve(domain, problem, "complete:1", 2000, false);
  ASSERT_TRUE(r.has_plan()) << r.message;  // a plan that does not validate is reported as a failure
  EXPECT_NEAR(r.makespan, 1.0 + kEpsilon + 1.0, 1e-6);
}

}  // namespace
}  // namespace mba::planner
