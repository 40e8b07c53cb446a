#include "viz/run_record.hpp"

#include <fmt/format.h>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "io/file_error.hpp"

namespace mba::viz {

namespace {

// Opens or closes an interval at t.
void toggle(std::vector<Interval>& intervals, bool on, double t) {
  const bool open = !intervals.empty() && intervals.back().to < 0.0;
  if (on && !open) intervals.push_back({t, -1.0});
  if (!on && open) intervals.back().to = t;
}

void close_all(std::vector<Interval>& intervals, double t) {
  if (!intervals.empty() && intervals.back().to < 0.0) intervals.back().to = t;
}

struct BadEvent : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Task ids are whole numbers from 0. A fraction, a negative or a huge
// number is not one, and converting it would be undefined, so it is refused.
std::uint64_t task_id(const nlohmann::json& id) {
  if (!id.is_number_unsigned()) throw BadEvent(fmt::format("a task id is a whole number from 0, not {}", id.dump()));
  return id.get<std::uint64_t>();
}

class Reader {
 public:
  RunRecord record;

  void read(const nlohmann::json& e) {
    const double t = e.at("t").get<double>();
    record.end = std::max(record.end, t);
    const std::string kind = e.at("event");
    if (kind == "run") return run(e);
    if (kind == "task_added") return added(e, t);
    if (kind == "task_status") return status(e, t);
    if (kind == "task_modified") {
      lane(e.at("task")).label = e.value("label", lane(e.at("task")).label);
      return;
    }
    if (kind == "task_removed") return gone(e.at("task"), t);
    if (kind == "selection") {
      for (const auto& id : e.at("selected")) toggle(lane(id).selected, true, t);
      for (const auto& id : e.at("deselected")) toggle(lane(id).selected, false, t);
      return;
    }
    if (kind == "activation") return activation(e, t);
    if (kind == "exploitation") return exploitation(e, t);
    if (kind == "pose") {
      record.path.push_back({t, {{e.at("x"), e.at("y")}, e.at("theta")}, doing()});
      return;
    }
    if (kind == "people") {
      const auto& at = e.at("positions");
      record.people.resize(std::max(record.people.size(), at.size()));
      for (std::size_t i = 0; i < at.size(); ++i) record.people[i].push_back({at[i].at(0), at[i].at(1)});
      return;
    }
    if (kind == "collision") {
      record.collisions.push_back({e.at("x"), e.at("y")});
      return;
    }
    if (kind == "planner") record.planner.push_back({t, e.value("enabled", false) ? "planner on" : "planner off"});
    if (kind == "planner_call") record.planner.push_back({t, e.value("summary", std::string{"plan"})});
  }

  void finish() {
    for (auto& [id, lane] : lanes_) {
      if (lane.present.to < 0.0) lane.present.to = record.end;
      for (auto* list : {&lane.selected, &lane.activated, &lane.exploited}) close_all(*list, record.end);
      record.tasks.push_back(lane);
    }
  }

 private:
  TaskLane& lane(const nlohmann::json& id) { return lanes_[task_id(id)]; }

  void run(const nlohmann::json& e) {
    record.scenario = e.value("scenario", std::string{});
    record.map_file = e.value("map", std::string{});
    for (const auto& [name, at] : e.at("waypoints").items()) record.waypoints[name] = {at.at(0), at.at(1)};
  }

  void added(const nlohmann::json& e, double t) {
    TaskLane& l = lane(e.at("task"));
    l.id = task_id(e.at("task"));
    l.type = e.at("type");
    l.source = e.at("source");
    l.label = e.value("label", l.type);
    l.parent = e.contains("parent") ? task_id(e.at("parent")) : 0;
    l.in_trace = e.value("in_trace", true);
    l.present = {t, -1.0};
    for (const auto& [name, value] : e.at("params").items()) {
      if (value.is_object() && value.contains("waypoint")) l.places[name] = value["waypoint"];
    }
  }

  void status(const nlohmann::json& e, double t) {
    const std::string s = e.at("status");
    if (s == "succeeded" || s == "failed" || s == "cancelled") gone(e.at("task"), t);
  }

  void gone(const nlohmann::json& id, double t) {
    TaskLane& l = lane(id);
    if (l.present.to < 0.0) l.present.to = t;
    for (auto* list : {&l.selected, &l.activated, &l.exploited}) close_all(*list, t);
  }

  // A behavior carries out a task; the pictures show it on that task's lane,
  // and on its parents' (a Goto leg on its ProceedTo's).
  std::vector<TaskLane*> line_of(std::uint64_t id) {
    std::vector<TaskLane*> line;
    for (std::uint64_t i = id; i != 0 && lanes_.contains(i); i = lanes_[i].parent) line.push_back(&lanes_[i]);
    return line;
  }

  void activation(const nlohmann::json& e, double t) {
    const std::string behavior = e.at("behavior");
    const std::uint64_t task = task_id(e.at("task"));
    const bool on = e.at("active");
    if (on) {
      carrying_[behavior] = task;
    } else {
      carrying_.erase(behavior);
    }
    // A behavior that stays in control while it moves on to another task
    // (Goto, leg after leg) is in control of the new task's line, not the old.
    const bool in_control = exploiting_.contains(behavior);
    for (TaskLane* l : line_of(task)) {
      count(active_[l->id], l->activated, on, t);
      if (in_control) count(exploited_[l->id], l->exploited, on, t);
    }
  }

  // Several behaviors may work for one lane at once (a Rest starting as the
  // last Goto leg ends): an interval lasts while any of them does.
  static void count(int& n, std::vector<Interval>& intervals, bool on, double t) {
    n = std::max(0, n + (on ? 1 : -1));
    toggle(intervals, n > 0, t);
  }

  void exploitation(const nlohmann::json& e, double t) {
    const std::string behavior = e.at("behavior");
    const bool on = e.at("exploited");
    if (on) {
      exploiting_.insert(behavior);
    } else {
      exploiting_.erase(behavior);
    }
    const auto it = carrying_.find(behavior);
    if (it == carrying_.end()) return;
    for (TaskLane* l : line_of(it->second)) count(exploited_[l->id], l->exploited, on, t);
  }

  // The behavior in control (the first, if fusion lets several).
  std::string doing() const { return exploiting_.empty() ? std::string{} : *exploiting_.begin(); }

  std::map<std::uint64_t, TaskLane> lanes_;
  std::map<std::string, std::uint64_t> carrying_;  // behavior -> task
  std::set<std::string> exploiting_;
  std::map<std::uint64_t, int> active_;     // by lane: behaviors active for it
  std::map<std::uint64_t, int> exploited_;  // by lane: behaviors in control for it
};

}  // namespace

RunRecord read_run(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw FileError(file, "cannot open the event log");
  Reader reader;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    try {
      reader.read(nlohmann::json::parse(line));
    } catch (const nlohmann::json::exception& e) {
      throw FileError(file, number, 0, fmt::format("not an MBA event: {}", e.what()));
    } catch (const BadEvent& e) {
      throw FileError(file, number, 0, fmt::format("not an MBA event: {}", e.what()));
    }
  }
  if (reader.record.map_file.empty()) throw FileError(file, "no 'run' event: not the event log of an MBA run");
  reader.finish();
  return reader.record;
}

}  // namespace mba::viz
