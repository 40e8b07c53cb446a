#include "scenario/scenario_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>
#include <stdexcept>

#include "application/application.hpp"
#include "application/application_file.hpp"
#include "application/paper_application.hpp"
#include "io/plain_name.hpp"
#include "io/yaml_file.hpp"
#include "nav/waypoints.hpp"

namespace mba {

namespace {

// More values than any part's settings hold: YAML's aliases can make a few
// hundred bytes stand for billions ("billion laughs").
constexpr std::size_t kMaxSettingValues = 10'000;

// Reads YAML into JSON for plug-in settings: numbers, booleans and strings
// keep their kinds; a number that is not finite stays text, which no
// setting of a number takes. Throws std::length_error past `left` values.
nlohmann::json to_json(const YAML::Node& node, std::size_t& left) {
  if (left == 0) throw std::length_error("too many values");
  --left;
  if (node.IsMap()) {
    auto object = nlohmann::json::object();
    for (const auto& e : node) object[e.first.Scalar()] = to_json(e.second, left);
    return object;
  }
  if (node.IsSequence()) {
    auto array = nlohmann::json::array();
    for (const auto& e : node) array.push_back(to_json(e, left));
    return array;
  }
  if (!node.IsScalar()) return nullptr;
  const std::string& s = node.Scalar();
  if (node.Tag() == "!") return s;  // quoted: a string
  try {
    std::size_t used = 0;
    const long long i = std::stoll(s, &used);
    if (used == s.size()) return i;
  } catch (const std::exception&) {
  }
  try {
    std::size_t used = 0;
    const double d = std::stod(s, &used);
    if (used == s.size() && std::isfinite(d)) return d;
  } catch (const std::exception&) {
  }
  if (s == "true" || s == "yes" || s == "on") return true;
  if (s == "false" || s == "no" || s == "off") return false;
  return s;
}

// A name that is one word of a path and of a table: letters, digits, '-',
// '_' and '.', not only dots, at most `longest` long.
bool plain_name(const std::string& name, std::size_t longest) {
  return is_plain_name(name, {.longest = longest, .also = "-_."});
}

class ScenarioReader {
 public:
  explicit ScenarioReader(const std::filesystem::path& path) : file_(path) {}

  ScenarioSpec read() {
    const YAML::Node& root = file_.root();
    file_.require_map(root, "scenario");
    file_.reject_unknown_keys(
        root,
        {"name", "application", "waypoints", "seed", "duration", "end_when_idle", "robot", "planner", "requests",
         "people", "doors", "sensors", "behaviors", "motivations", "architecture"},
        "scenario");
    ScenarioSpec s;
    s.file = file_.path();
    s.name = file_.get<std::string>(root, "name", "the scenario's name");
    // The run goes to runs/<name>: a path there would write elsewhere.
    if (!plain_name(s.name, 100))
      file_.fail(root["name"], fmt::format("name: expected letters, digits, '-', '_' or '.' (up to 100, not only "
                                           "dots), as runs/<name> is where the run goes; got '{}'",
                                           s.name));
    s.waypoints = file_.resolve(file_.get<std::string>(root, "waypoints", "a waypoints file, relative to this file"));
    try {
      places_ = nav::load_waypoints(s.waypoints);
    } catch (const FileError& e) {
      file_.fail(root["waypoints"], fmt::format("waypoints: {}", e.what()));
    }
    if (root["application"]) {
      s.application = file_.resolve(file_.get<std::string>(root, "application", "an application file"));
      try {
        application_ = app::load_application(s.application);
      } catch (const FileError& e) {
        file_.fail(root["application"], fmt::format("application: {}", e.what()));
      }
    }
    s.seed = file_.get_or<std::uint64_t>(root, "seed", 1, "a whole number");
    if (root["duration"]) s.duration = time(root["duration"], "duration");
    s.end_when_idle = file_.get_or<bool>(root, "end_when_idle", true, "true or false");
    read_robot(root["robot"], s);
    read_requests(root["requests"], s);
    read_people(root["people"], s);
    read_doors(root["doors"], s);
    read_sensors(root["sensors"], s);
    if (root["behaviors"]) s.behaviors = settings(root["behaviors"], "behaviors", s);
    if (root["motivations"]) s.motivations = settings(root["motivations"], "motivations", s);
    read_planner(root["planner"], s);
    read_architecture(root["architecture"], root["behaviors"], s);
    s.loaded_waypoints = std::make_shared<const nav::WaypointMap>(std::move(places_));
    s.loaded_application = std::make_shared<const app::Application>(std::move(application_));
    return s;
  }

 private:
  TimePoint time(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar()) file_.fail(node, fmt::format("{}: expected a time, \"mm:ss\" or seconds", what));
    const auto t = parse_mission_time(node.Scalar());
    if (!t) file_.fail(node, fmt::format("{}: expected a time, \"mm:ss\" or seconds, got '{}'", what, node.Scalar()));
    return *t;
  }

  Duration seconds_of(const YAML::Node& node, const std::string& what) const {
    const double s = file_.as<double>(node, what, "a positive number of seconds");
    if (!(s > 0.0 && s <= kMaxMissionSeconds))
      file_.fail(node, fmt::format("{}: expected a positive number of seconds up to {:g}, got {}", what,
                                   kMaxMissionSeconds, node.Scalar()));
    return seconds(s);
  }

  // A request's value to the planner: a goal it drops first when not all fit.
  std::optional<double> priority_of(const YAML::Node& request) const {
    if (!request["priority"]) return std::nullopt;
    return file_.as<double>(request["priority"], "priority", "a number (higher is kept first)");
  }

  std::string place(const YAML::Node& node, const std::string& what) const {
    const auto name = file_.as<std::string>(node, what, "a waypoint name");
    if (name != "dock" && places_.find(name) == nullptr) {
      std::string known;
      for (const auto& w : places_.waypoints) known += (known.empty() ? "" : ", ") + w.name;
      file_.fail(node, fmt::format("{}: unknown waypoint '{}' (known: {}, dock)", what, name, known));
    }
    return name;
  }

  Vec2 point(const YAML::Node& node, const std::string& what) const {
    if (node.IsSequence()) {
      if (node.size() != 2) file_.fail(node, fmt::format("{}: expected a waypoint name or [x, y]", what));
      const Vec2 p{file_.as<double>(node[0], what, "a number"), file_.as<double>(node[1], what, "a number")};
      if (!places_.map.grid.cell_of(p)) file_.fail(node, fmt::format("{}: ({}, {}) is off the map", what, p.x, p.y));
      return p;
    }
    const std::string name = place(node, what);
    return name == "dock" ? places_.dock.position : places_.at(name).position;
  }

  void read_robot(const YAML::Node& node, ScenarioSpec& s) const {
    if (!node) return;
    file_.require_map(node, "robot");
    file_.reject_unknown_keys(
        node, {"start", "yaw", "max_speed", "battery", "battery_wh", "standing_w", "driving_w", "charging_w"}, "robot");
    if (node["start"]) s.start = place(node["start"], "robot start");
    s.start_yaw = file_.get_or<double>(node, "yaw", 0.0, "a heading in radians");
    s.max_speed = file_.get_or<double>(node, "max_speed", 0.5, "a positive speed in m/s");
    // The bounds of the Plan motivation's top_speed, which it becomes.
    if (!(s.max_speed >= 0.01 && s.max_speed <= 10.0))
      file_.fail(node["max_speed"],
                 fmt::format("max_speed: expected a speed from 0.01 to 10 m/s, got {}", node["max_speed"].Scalar()));
    s.battery = file_.get_or<double>(node, "battery", 1.0, "a state of charge between 0 and 1");
    if (s.battery < 0.0 || s.battery > 1.0) {
      file_.fail(node["battery"], "battery: expected a state of charge between 0 and 1");
    }
    s.battery_wh = file_.get_or<double>(node, "battery_wh", s.battery_wh, "a positive capacity in watt-hours");
    if (!(s.battery_wh > 0.0)) file_.fail(node["battery_wh"], "battery_wh: expected a positive capacity in watt-hours");
    const auto watts = [&](const char* key, double& value) {
      value = file_.get_or<double>(node, key, value, "a power in watts, 0 or more");
      if (!(value >= 0.0)) file_.fail(node[key], fmt::format("{}: expected a power in watts, 0 or more", key));
    };
    watts("standing_w", s.standing_w);
    watts("driving_w", s.driving_w);
    watts("charging_w", s.charging_w);
  }

  // `planner:` is the file's name for the Plan motivation's settings: they
  // join those under `motivations: Plan`, which Plan declares and checks
  // itself when the run makes it (a refusal points at the key's line,
  // noted here, and names the section it was written in).
  void read_planner(const YAML::Node& node, ScenarioSpec& s) const {
    if (!node) return;
    file_.require_map(node, "planner");
    note_place(s, "planner", node);
    nlohmann::json& plan = s.motivations[std::string{kPlannerPart}];
    if (plan.is_null()) plan = nlohmann::json::object();
    if (!plan.is_object()) return;  // Plan's Settings refuse it, at `motivations: Plan`
    const nlohmann::json section = settings_json(node, "planner");
    for (const auto& setting : node) {
      const std::string key = setting.first.Scalar();
      if (plan.contains(key))
        file_.fail(setting.first, fmt::format("planner: '{}' given under motivations: Plan too; give it once", key));
      note_place(s, "planner." + key, setting.first);
      plan[key] = section.at(key);
    }
  }

  void read_requests(const YAML::Node& list, ScenarioSpec& s) const {
    if (!list) return;
    if (!list.IsSequence()) file_.fail(list, "requests: expected a list of requests");
    std::set<std::string> ids;
    TimePoint last = mission_start();
    int anonymous = 0;
    for (const auto& r : list) {
      file_.require_map(r, "request");
      file_.reject_unknown_keys(r, {"at", "id", "guard", "deliver", "type", "params", "priority", "cancel", "planner"},
                                "request");
      if (!r["at"]) file_.fail(r, "request: missing field 'at' (when it is made)");
      const TimePoint at = time(r["at"], "at");
      if (at < last) {
        file_.fail(r["at"], fmt::format("at: requests must be in time order, but {} comes after {}", format_mm_ss(at),
                                        format_mm_ss(last)));
      }
      last = at;
      const int actions = (r["guard"] ? 1 : 0) + (r["deliver"] ? 1 : 0) + (r["type"] ? 1 : 0) + (r["cancel"] ? 1 : 0) +
                          (r["planner"] ? 1 : 0);
      if (actions != 1) file_.fail(r, "request: expected exactly one of type, guard, deliver, cancel or planner");
      if (!r["type"] && r["params"]) file_.fail(r["params"], "params: only a request with a type has them");
      if (!r["type"] && r["priority"]) file_.fail(r["priority"], "priority: give it inside guard or deliver");
      if (r["planner"]) {
        const auto v = file_.as<std::string>(r["planner"], "planner", "on or off");
        if (v != "on" && v != "off" && v != "true" && v != "false") {
          file_.fail(r["planner"], fmt::format("planner: expected on or off, got '{}'", v));
        }
        s.planner_switches.push_back({at, v == "on" || v == "true"});
        continue;
      }
      UserRequest u;
      u.at = at;
      u.id = r["id"] ? file_.as<std::string>(r["id"], "id", "a name") : fmt::format("request{}", ++anonymous);
      // Ids name tasks in traces, tables and on the wire: one word each.
      if (!plain_name(u.id, 64))
        file_.fail(r["id"], fmt::format("id: expected letters, digits, '-', '_' or '.' (up to 64); got '{}'", u.id));
      if (!ids.insert(u.id).second) file_.fail(r["id"], fmt::format("id: '{}' is used twice", u.id));
      if (const auto t = r["type"]) {
        u.what = task_request(r);
      } else if (const auto g = r["guard"]) {
        file_.require_map(g, "guard");
        file_.reject_unknown_keys(g, {"area", "start", "duration", "priority"}, "guard");
        if (!g["area"] || !g["start"] || !g["duration"]) {
          file_.fail(g, "guard: expected area (a waypoint), start (a time) and duration (seconds)");
        }
        u.what = guard_request(place(g["area"], "guard area"), time(g["start"], "guard start"),
                               seconds_of(g["duration"], "guard duration"), priority_of(g));
      } else if (const auto d = r["deliver"]) {
        file_.require_map(d, "deliver");
        file_.reject_unknown_keys(d, {"from", "to", "priority"}, "deliver");
        if (!d["from"] || !d["to"]) file_.fail(d, "deliver: expected from and to (waypoints)");
        u.what = delivery_request(place(d["from"], "deliver from"), place(d["to"], "deliver to"), priority_of(d));
      } else {
        const auto target = file_.as<std::string>(r["cancel"], "cancel", "the id of an earlier request");
        if (!ids.contains(target)) {
          file_.fail(r["cancel"], fmt::format("cancel: no earlier request has the id '{}'", target));
        }
        u.what = CancelRequest{target};
        ids.erase(u.id);  // a cancellation's own id names nothing
      }
      s.requests.push_back(std::move(u));
    }
  }

  // {type: Guard, params: {area: p6, start: "8:00", duration: 200}}: a
  // task of a type the application declares, each parameter of its kind.
  TaskRequest task_request(const YAML::Node& r) const {
    TaskRequest t;
    t.type = file_.as<std::string>(r["type"], "type", "a task type of the application");
    const app::TaskType* type = application_.find(t.type);
    if (type == nullptr) {
      std::string known;
      for (const auto& k : application_.types) known += (known.empty() ? "" : ", ") + k.info.name;
      file_.fail(r["type"], fmt::format("type: the application {} has no task type '{}' (it has: {})",
                                        application_.name, t.type, known));
    }
    const YAML::Node params = r["params"];
    if (params) file_.require_map(params, "params");
    for (const ParamSpec& p : type->info.params) {
      if (app::is_framework_param(p.name)) continue;
      const YAML::Node v = params ? params[p.name] : YAML::Node{};
      if (!v) {
        if (p.required)
          file_.fail(params ? params : r,
                     fmt::format("params: {} needs '{}' (a {})", t.type, p.name, to_string(p.kind)));
        continue;
      }
      const std::string what = fmt::format("{} {}", t.type, p.name);
      switch (p.kind) {
        case ParamKind::Waypoint: t.params.set(p.name, WaypointRef{place(v, what)}); break;
        case ParamKind::Point: t.params.set(p.name, point(v, what)); break;
        case ParamKind::Time: t.params.set(p.name, time(v, what)); break;
        case ParamKind::Interval: t.params.set(p.name, seconds_of(v, what)); break;
        case ParamKind::Number: t.params.set(p.name, file_.as<double>(v, what, "a number")); break;
        case ParamKind::Text: t.params.set(p.name, file_.as<std::string>(v, what, "a text")); break;
      }
    }
    if (params)
      for (const auto& e : params)
        if (type->info.params.end() == std::ranges::find(type->info.params, e.first.Scalar(), &ParamSpec::name) ||
            app::is_framework_param(e.first.Scalar()))
          file_.fail(e.first, fmt::format("params: {} has no parameter '{}'", t.type, e.first.Scalar()));
    t.priority = priority_of(r);
    return t;
  }

  void read_people(const YAML::Node& list, ScenarioSpec& s) const {
    if (!list) return;
    if (!list.IsSequence()) file_.fail(list, "people: expected a list of people");
    for (const auto& p : list) {
      file_.require_map(p, "person");
      file_.reject_unknown_keys(p, {"route", "speed", "start", "radius", "loop"}, "person");
      sim::Person person;
      const YAML::Node route = p["route"];
      if (!route || !route.IsSequence() || route.size() == 0) {
        file_.fail(route ? route : p, "person: expected a route (a list of waypoints, [x, y] or {at, wait})");
      }
      for (const auto& step : route) {
        if (step.IsMap()) {
          file_.reject_unknown_keys(step, {"at", "wait"}, "route point");
          if (!step["at"]) file_.fail(step, "route point: missing field 'at'");
          const double wait = file_.get_or<double>(step, "wait", 0.0, "a number of seconds");
          if (!(wait >= 0.0 && wait <= kMaxMissionSeconds))
            file_.fail(step["wait"], fmt::format("wait: expected seconds from 0 to {:g}, got {}", kMaxMissionSeconds,
                                                 step["wait"].Scalar()));
          person.route.push_back({point(step["at"], "route point"), wait});
        } else {
          person.route.push_back({point(step, "route point"), 0.0});
        }
      }
      person.speed = file_.get_or<double>(p, "speed", 1.0, "a speed in m/s");
      if (!(person.speed > 0.0 && person.speed <= 10.0))
        file_.fail(p["speed"],
                   fmt::format("speed: expected a walking speed above 0, up to 10 m/s, got {}", p["speed"].Scalar()));
      person.start = p["start"] ? time(p["start"], "start") : mission_start();
      person.radius = file_.get_or<double>(p, "radius", 0.25, "a radius in metres");
      if (!(person.radius > 0.0 && person.radius <= 5.0))
        file_.fail(p["radius"], fmt::format("radius: expected metres above 0, up to 5, got {}", p["radius"].Scalar()));
      person.loop = file_.get_or<bool>(p, "loop", false, "true or false");
      s.people.push_back(std::move(person));
    }
  }

  void read_doors(const YAML::Node& list, ScenarioSpec& s) const {
    if (!list) return;
    if (!list.IsSequence()) file_.fail(list, "doors: expected a list of doors");
    for (const auto& d : list) {
      file_.require_map(d, "door");
      file_.reject_unknown_keys(d, {"segment", "closed"}, "door");
      const YAML::Node seg = d["segment"];
      if (!seg || !seg.IsSequence() || seg.size() != 4)
        file_.fail(seg ? seg : d, "door: expected segment: [x1, y1, x2, y2]");
      sim::Door door{{file_.as<double>(seg[0], "segment", "a number"), file_.as<double>(seg[1], "segment", "a number")},
                     {file_.as<double>(seg[2], "segment", "a number"), file_.as<double>(seg[3], "segment", "a number")},
                     false,
                     {}};
      const YAML::Node closed = d["closed"];
      if (!closed || !closed.IsSequence()) file_.fail(closed ? closed : d, "door: expected closed: [[from, to], ...]");
      TimePoint last = mission_start();
      for (const auto& interval : closed) {
        if (!interval.IsSequence() || interval.size() != 2) file_.fail(interval, "closed: expected [from, to]");
        const TimePoint from = time(interval[0], "closed from");
        const TimePoint to = time(interval[1], "closed to");
        if (from < last || to <= from) file_.fail(interval, "closed: intervals must be in order and not empty");
        if (from == mission_start()) {
          door.initially_closed = true;
        } else {
          door.toggles.push_back(from);
        }
        door.toggles.push_back(to);
        last = to;
      }
      s.doors.push_back(std::move(door));
    }
  }

  void read_sensors(const YAML::Node& node, ScenarioSpec& s) const {
    if (!node) return;
    file_.require_map(node, "sensors");
    file_.reject_unknown_keys(node, {"localization", "laser_noise", "laser_dropout", "odometry_noise"}, "sensors");
    s.localization = file_.get_or<bool>(node, "localization", true, "true or false");
    s.laser_noise = file_.get_or<double>(node, "laser_noise", s.laser_noise, "metres");
    s.laser_dropout = file_.get_or<double>(node, "laser_dropout", s.laser_dropout, "a probability");
    s.odometry_noise = file_.get_or<double>(node, "odometry_noise", s.odometry_noise, "a relative error");
  }

  // The parts and their wiring: the application's laid over the paper's,
  // this file's over that. Whether the registries know the names is checked
  // when the run makes them (a program may register its own).
  void read_architecture(const YAML::Node& node, const YAML::Node& behaviors, ScenarioSpec& s) const {
    if (application_.architecture) lay_over(s.architecture, *application_.architecture, s.setting_places);
    if (behaviors && behaviors["order"]) {
      if (node && node["order"])
        file_.fail(behaviors["order"], "behaviors order: given in architecture too; give it once, there");
      s.architecture.order = app::part_names(file_, behaviors["order"], "behaviors order");
      s.behaviors.erase("order");
    }
    if (node) lay_over(s.architecture, app::read_architecture_section(file_, node), s.setting_places);
  }

  // A section of settings by part; where each part and setting is goes
  // into the spec, for the parts to be checked against when the run starts.
  nlohmann::json settings(const YAML::Node& node, const std::string& what, ScenarioSpec& s) const {
    file_.require_map(node, what);
    for (const auto& part : node) {
      const std::string name = what + "." + part.first.Scalar();
      note_place(s, name, part.first);
      if (part.second.IsMap())
        for (const auto& setting : part.second) note_place(s, name + "." + setting.first.Scalar(), setting.first);
    }
    return settings_json(node, what);
  }

  nlohmann::json settings_json(const YAML::Node& node, std::string_view what) const {
    std::size_t left = kMaxSettingValues;
    try {
      return to_json(node, left);
    } catch (const std::length_error&) {
      file_.fail(node, fmt::format("{}: more than {} values (aliases that stand for more than they show?)", what,
                                   kMaxSettingValues));
    }
  }

  void note_place(ScenarioSpec& s, const std::string& name, const YAML::Node& at) const {
    if (!at.Mark().is_null()) s.setting_places[name] = app::place_of(file_, at);
  }

  YamlFile file_;
  nav::WaypointMap places_;
  app::Application application_ = app::paper_application();
};

}  // namespace

ScenarioSpec load_scenario(const std::filesystem::path& file) { return ScenarioReader{file}.read(); }

}  // namespace mba
