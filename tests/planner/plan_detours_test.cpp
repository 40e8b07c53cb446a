#include <fmt/format.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "pddl/ground_task.hpp"
#include "pddl/parser.hpp"
#include "pddl/validator.hpp"
#include "planner/builtin_planner.hpp"

namespace mba::planner {
namespace {

pddl::Domain challenge_domain() {
  std::ifstream in(MBA_SOURCE_DIR "/domains/challenge/domain.pddl");
  std::stringstream text;
  text << in.rdbuf();
  return pddl::parse_domain(text.str(), "domain.pddl");
}

// Four places in a square, 10 m a side (14 m across), and the dock; the
// desk opens at 300 s: a first plan has time to spare on the way.
std::string waiting_problem() {
  const std::vector<std::string> places{"hall", "desk", "room_b", "room_c", "dock"};
  const std::vector<std::vector<double>> at{{0, 0}, {10, 0}, {10, 10}, {0, 10}, {5, -5}};
  std::string fluents;
  for (std::size_t i = 0; i < places.size(); ++i) {
    for (std::size_t j = 0; j < places.size(); ++j) {
      if (i == j) continue;
      const double d = std::hypot(at[i][0] - at[j][0], at[i][1] - at[j][1]);
      fluents += fmt::format("(= (distance {} {}) {})\n", places[i], places[j], d);
    }
    fluents += fmt::format("(= (to-dock {}) {})\n", places[i], std::hypot(at[i][0] - at[4][0], at[i][1] - at[4][1]));
  }
  return fmt::format(R"(
(define (problem waiting) (:domain challenge)
  (:objects r - robot hall desk room_b room_c dock - waypoint k - registration)
  (:init (at r hall) (idle r) (fresh r) (dock dock) (desk-at k desk)
    {}
    (= (speed r) 0.5) (= (battery r) 0.9) (= (reserve) 0.3) (= (drain-per-metre) 0.007)
    (= (dock-factor) 1.5) (= (dock-reserve) 0.08) (= (charge-rate) 0.005) (= (message-time) 5)
    (= (carried r) 0) (= (capacity r) 10) (= (register-time) 20) (= (travelled) 0)
    (at 300 (desk-open k)) (at 900 (not (desk-open k))))
  (:goal (registered k))
  (:metric minimize (+ (total-time) (* 0.001 (travelled)))))
)",
                     fluents);
}

// A first plan, which no later phase improves, waits for the desk; whatever
// it drove in the wait, the robot is sent straight there: one move, no
// further than the 10 m from the hall.
TEST(PlanDetours, AFirstPlanGoesStraightToWhatItWaitsFor) {
  const pddl::Domain domain = challenge_domain();
  const pddl::Problem problem = pddl::parse_problem(waiting_problem(), "waiting.pddl", domain);
  BuiltinPlanner planner;
  const PlanResult r = planner.plan(PlanRequest{&domain, &problem, std::chrono::seconds(5), false}, std::stop_token{});
  ASSERT_TRUE(r.has_plan());
  ASSERT_EQ(r.plan->steps.size(), 2U) << pddl::write_plan(*r.plan);
  EXPECT_EQ(r.plan->steps[0].action, "goto");
  EXPECT_EQ(r.plan->steps[0].args.back(), "desk");
  EXPECT_EQ(r.plan->steps[1].action, "register");
  const auto check = pddl::validate(pddl::ground(domain, problem), *r.plan);
  ASSERT_TRUE(check.valid) << check.describe();
  EXPECT_NEAR(check.makespan, 320.0, 0.1);
  ASSERT_TRUE(check.metric);
  EXPECT_NEAR(*check.metric, 320.0 + 0.001 * 10.0, 0.1) << "10 m driven";
}

}  // namespace
}  // namespace mba::planner
