#include "demo_world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/angle.hpp"

namespace mba::demo {

namespace {

constexpr double kLaserRange = 5.0;

// Distance from p along heading to the room's walls.
double range_to_walls(Vec2 p, double heading, const Room& room) {
  const double dx = std::cos(heading);
  const double dy = std::sin(heading);
  double best = std::numeric_limits<double>::infinity();
  if (dx > 1e-9) best = std::min(best, (room.width - p.x) / dx);
  if (dx < -1e-9) best = std::min(best, -p.x / dx);
  if (dy > 1e-9) best = std::min(best, (room.height - p.y) / dy);
  if (dy < -1e-9) best = std::min(best, -p.y / dy);
  return std::min(best, kLaserRange);
}

class AvoidBehavior final : public Behavior {
 public:
  BehaviorOutput compute(const Percepts& p, TimePoint) override {
    BehaviorOutput out;
    const auto& ranges = p.laser->ranges;  // left, ahead, right
    if (ranges[1] < 0.6 && p.velocity.linear > 0.01)
      out.command = MotorCommand{0.0, ranges[0] > ranges[2] ? 1.0 : -1.0};
    return out;
  }
};

class WanderBehavior final : public Behavior {
 public:
  BehaviorOutput compute(const Percepts&, TimePoint now) override {
    return {MotorCommand{0.3, 0.4 * std::sin(to_seconds(now) / 3.0)}, {}, {}};
  }
};

class GotoBehavior final : public Behavior {
 public:
  void activate(const Parameters& params) override { target_ = *params.get<Vec2>("target"); }
  BehaviorOutput compute(const Percepts& p, TimePoint) override {
    const Vec2 to_go = target_ - p.pose().position;
    BehaviorOutput out;
    if (to_go.norm() < 0.2) {
      out.result = {BehaviorState::Succeeded, 1.0, {}};
      return out;
    }
    const double turn = angle_difference(std::atan2(to_go.y, to_go.x), p.pose().theta);
    out.command =
        MotorCommand{std::abs(turn) < 0.5 ? std::min(0.5, to_go.norm()) : 0.0, std::clamp(2.0 * turn, -1.0, 1.0)};
    out.result.progress = std::clamp(1.0 - to_go.norm() / 10.0, 0.0, 1.0);
    return out;
  }

 private:
  Vec2 target_;
};

class SurviveMotivation final : public Motivation {
 public:
  SourceKind kind() const override { return SourceKind::Instinctual; }
  Duration period() const override { return seconds(1.0); }
  void start(MotivationContext& c) override { c.recommend(c.submit("Avoid"), Recommendation::Recommend); }
  void tick(MotivationContext&) override {}
};

class ExploreMotivation final : public Motivation {
 public:
  SourceKind kind() const override { return SourceKind::Instinctual; }
  Duration period() const override { return seconds(0.5); }
  void start(MotivationContext& c) override { wander_ = c.submit("Wander"); }
  void tick(MotivationContext& c) override {
    const bool busy = !c.workspace().query({.type = "Goto", .open_only = true}).empty();
    c.recommend(wander_, busy ? Recommendation::Neutral : Recommendation::Recommend);
  }

 private:
  TaskId wander_;
};

// Takes the user's requests at their times; removes a request once it is done.
class ObeyMotivation final : public Motivation {
 public:
  SourceKind kind() const override { return SourceKind::Instinctual; }
  Duration period() const override { return seconds(0.1); }
  void start(MotivationContext& c) override {
    done_ = c.workspace().subscribe({.type = "Goto", .kinds = {TaskEventKind::StatusChanged}},
                                    [&ws = c.workspace()](const TaskEvent& e) {
                                      if (!e.task.is_open()) ws.remove(e.task.id);
                                    });
  }
  void tick(MotivationContext& c) override {
    while (next_ < requests_.size() && requests_[next_].at <= c.now()) {
      c.recommend(c.submit("Goto", {{"target", requests_[next_].target}}), Recommendation::Recommend);
      ++next_;
    }
  }

 private:
  std::vector<Request> requests_ = demo_requests();
  std::size_t next_ = 0;
  Subscription done_;
};

}  // namespace

void PointRobot::step(MotorCommand command, Duration dt, const Room& room) {
  const double s = to_seconds(dt);
  const double theta = normalize_angle(pose_.theta + command.angular * s);
  const Vec2 next = pose_.position + Vec2{std::cos(theta), std::sin(theta)} * (command.linear * s);
  pose_.theta = theta;
  velocity_ = {0.0, command.angular};
  const bool inside = next.x > 0.2 && next.x < room.width - 0.2 && next.y > 0.2 && next.y < room.height - 0.2;
  if (!inside) return;  // the wall stops it
  distance_ += mba::distance(pose_.position, next);
  velocity_.linear = command.linear;
  pose_.position = next;
}

Percepts PointRobot::sense(const Room& room, TimePoint now) const {
  Percepts p;
  p.stamp = now;
  p.odometry = pose_;
  p.velocity = velocity_;
  LaserScan scan;
  scan.stamp = now;
  scan.angle_min = -0.6;
  scan.angle_increment = 0.6;
  scan.range_max = kLaserRange;
  for (int i = 0; i < 3; ++i)
    scan.ranges.push_back(
        range_to_walls(pose_.position, pose_.theta + scan.angle_of(static_cast<std::size_t>(2 - i)), room));
  p.laser = std::move(scan);
  return p;
}

void register_task_types(TaskTypeRegistry& types) {
  types.add({"Avoid", "A", {}, true, "keep clear of walls"});
  types.add({"Wander", "W", {}, true, "roam the room"});
  types.add({"Goto", "G2", {{"target", ParamKind::Point, true, true}}, true, "drive to a point"});
}

void register_behaviors(BehaviorRegistry& behaviors) {
  behaviors.add<AvoidBehavior>("Avoid");
  behaviors.add<WanderBehavior>("Wander");
  behaviors.add<GotoBehavior>("Goto");
}

void register_motivations(MotivationRegistry& motivations) {
  motivations.add<SurviveMotivation>("Survive", {"S"});
  motivations.add<ExploreMotivation>("Explore", {"E"});
  motivations.add<ObeyMotivation>("Obey", {"O"});
}

std::vector<Request> demo_requests() { return {{at_seconds(10), {9.0, 2.5}}, {at_seconds(40), {3.0, 1.5}}}; }

}  // namespace mba::demo
