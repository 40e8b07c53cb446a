// A search phase of one's own: one class and one registration, composed
// with the standard phases by the schedule's text, without touching src/.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

#include "pddl/parser.hpp"
#include "pddl/validator.hpp"
#include "planner/best_first_phases.hpp"
#include "planner/builtin_planner.hpp"
#include "planner/phase_registry.hpp"

namespace mba::planner {
namespace {

using namespace std::chrono_literals;
using ::testing::HasSubstr;

const char* kDomain = R"(
(define (domain walk) (:requirements :typing :durative-actions)
  (:types place)
  (:predicates (at ?p - place) (road ?a ?b - place))
  (:durative-action go :parameters (?a ?b - place) :duration (= ?duration 5)
    :condition (and (at start (at ?a)) (at start (road ?a ?b)))
    :effect (and (at start (not (at ?a))) (at end (at ?b)))))
)";
const char* kProblem = R"(
(define (problem w) (:domain walk) (:objects a b c d - place)
  (:init (at a) (road a b) (road a d) (road b c) (road d c) (road a c))
  (:goal (at c)))
)";

// A researcher's phase: weighted A* by time that says how often it ran,
// with the weight its schedule gives it.
class CountedPhase final : public SearchPhase {
 public:
  CountedPhase(double weight, int* runs) : weight_(weight), runs_(runs) {}
  bool run(SearchContext& search, bool last, std::stop_token stop, SearchOutcome& out) override {
    ++*runs_;
    return best_first_search(search, weight_, last, Guidance::Makespan, stop, out) == PhaseEnd::Exhausted;
  }

 private:
  double weight_;
  int* runs_;
};

struct Registered {
  PhaseRegistry registry;
  int runs = 0;
  Registered() {
    register_standard_phases(registry);
    registry.add({"counted", "WEIGHT", "weighted A* by time, counted",
                  [](double w) -> std::optional<std::string> {
                    if (w < 1.0) return "a weight is at least 1";
                    return std::nullopt;
                  },
                  [this](double w) { return std::make_unique<CountedPhase>(w, &runs); }});
  }
};

TEST(PhaseRegistry, APhaseOfOnesOwnRunsInTheScheduleItIsNamedIn) {
  Registered r;
  const auto domain = pddl::parse_domain(kDomain, "walk.pddl");
  const auto problem = pddl::parse_problem(kProblem, "w.pddl", domain);
  SearchOptions options;
  options.registry = &r.registry;
  options.phases = r.registry.parse("beam:1,counted:2");
  ASSERT_EQ(options.phases.size(), 2U);
  EXPECT_EQ(options.phases[1].kind, "counted");
  EXPECT_EQ(options.phases[1].parameter, 2.0);
  BuiltinPlanner planner(options);
  // Anytime: the beam's plan does not end the search, and the beam, one
  // state wide, leaves states out: the counted phase runs after it.
  const PlanResult result = planner.plan(PlanRequest{&domain, &problem, 10000ms, true}, std::stop_token{});
  ASSERT_TRUE(result.plan) << result.message;
  EXPECT_EQ(r.runs, 1);
  // a to c directly: one step of 5 s, proven best by the counted phase's A*.
  EXPECT_EQ(result.plan->steps.size(), 1U);
  EXPECT_EQ(result.status, PlanStatus::SolvedOptimal);
}

TEST(PhaseRegistry, ItsParameterIsCheckedAndItsNameListed) {
  Registered r;
  EXPECT_THAT(r.registry.names(), HasSubstr("complete:WEIGHT or counted:WEIGHT"));
  try {
    (void)r.registry.parse("counted:0.5");
    FAIL() << "accepted a weight below 1";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("search phase 'counted:0.5': a weight is at least 1"));
  }
  EXPECT_THROW(r.registry.add({"counted", "", "again", {}, [](double) { return std::unique_ptr<SearchPhase>{}; }}),
               std::invalid_argument);
  EXPECT_THROW((void)r.registry.make(PhaseSpec{"nowhere", 0}), std::invalid_argument);
}

}  // namespace
}  // namespace mba::planner
