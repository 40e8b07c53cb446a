#include "application/application_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <set>
#include <sstream>

#include "io/plain_name.hpp"
#include "io/text_file.hpp"
#include "io/yaml_file.hpp"
#include "pddl/parser.hpp"

namespace mba::app {
namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

// The slots a template may use, and which of them hold numbers.
struct Slots {
  std::set<std::string, std::less<>> names;    // fill atoms: objects
  std::set<std::string, std::less<>> numbers;  // fill expressions
};

class ApplicationReader {
 public:
  ApplicationReader(const std::filesystem::path& file, std::string_view text, const ReadFile& read)
      : file_(file, text), read_(read) {}

  Application read() {
    const YAML::Node& root = file_.root();
    file_.require_map(root, "application file");
    file_.reject_unknown_keys(root,
                              {"application", "description", "constants", "task_types", "planning", "architecture"},
                              "application file");
    app_.file = file_.path();
    app_.name = file_.get<std::string>(root, "application", "the application's name");
    // It names the application in traces and summaries, and a user may make
    // a folder of it: one word.
    if (!is_plain_name(app_.name, {.longest = 100}))
      file_.fail(root["application"],
                 fmt::format("application: expected one word of letters, digits, '-' and '_' (at most 100), got "
                             "'{}'",
                             app_.name));
    app_.description = file_.get_or<std::string>(root, "description", "", "a sentence");
    if (const YAML::Node c = root["constants"]) {
      file_.require_map(c, "constants");
      for (const auto& e : c)
        app_.constants[e.first.Scalar()] = file_.as<double>(e.second, e.first.Scalar(), "a number");
    }
    // The planning model first: the types' templates are checked against its domain.
    if (const YAML::Node p = root["planning"]) read_planning(p);
    const YAML::Node types = root["task_types"];
    if (!types) file_.fail(root, "missing field 'task_types' (the tasks the robot can be asked for)");
    file_.require_map(types, "task_types");
    for (const auto& e : types) read_type(e.first, e.second);
    if (app_.planning) check_actions(root["planning"]);
    if (const YAML::Node a = root["architecture"]) app_.architecture = read_architecture_section(file_, a);
    return std::move(app_);
  }

 private:
  template <class F>
  auto parsed(const YAML::Node& at, F&& parse) {
    try {
      return parse();
    } catch (const std::invalid_argument& e) {
      file_.fail(at, e.what());
    }
  }

  AtomTemplate atom(const YAML::Node& node, std::string_view what) {
    const auto text = file_.as<std::string>(node, what, "an atom such as (at {robot} {place})");
    return parsed(node, [&] { return AtomTemplate::parse(text); });
  }

  Expression expression(const YAML::Node& node, std::string_view what) {
    const auto text = file_.as<std::string>(node, what, "a number or an expression such as {start} - 10");
    return parsed(node, [&] { return Expression::parse(text); });
  }

  std::vector<AtomTemplate> atoms(const YAML::Node& node, std::string_view what) {
    std::vector<AtomTemplate> out;
    if (!node) return out;
    if (!node.IsSequence()) file_.fail(node, fmt::format("{}: expected a list of atoms", what));
    for (const auto& a : node) out.push_back(atom(a, what));
    return out;
  }

  // The model's predicates and functions, with the slots the template may fill.
  void check_atom(const YAML::Node& at, const AtomTemplate& t, bool function, const Slots& slots) {
    const pddl::Domain& d = app_.planning->domain;
    const auto& list = function ? d.functions : d.predicates;
    const auto it = std::ranges::find(list, t.predicate(), &pddl::Skeleton::name);
    const bool derived = std::ranges::any_of(d.derived, [&](const auto& r) { return r.head.name == t.predicate(); });
    if (it == list.end() && !derived)
      file_.fail(at, fmt::format("{}: the domain {} has no {} '{}'", t.text(), d.name,
                                 function ? "function" : "predicate", t.predicate()));
    if (it != list.end() && it->parameters.size() != t.arity())
      file_.fail(at, fmt::format("{}: '{}' takes {} arguments in the domain, not {}", t.text(), t.predicate(),
                                 it->parameters.size(), t.arity()));
    for (const auto& s : t.slots())
      if (!slots.names.contains(s))
        file_.fail(at, fmt::format("{}: unknown slot {{{}}} (known here: {})", t.text(), s,
                                   joined({slots.names.begin(), slots.names.end()})));
  }

  void check_expression(const YAML::Node& at, const Expression& e, const Slots& slots) {
    for (const auto& n : e.names())
      if (!slots.numbers.contains(n))
        file_.fail(at, fmt::format("{}: unknown number {{{}}} (known here: {})", e.text(), n,
                                   joined({slots.numbers.begin(), slots.numbers.end()})));
  }

  std::vector<FluentTemplate> fluents(const YAML::Node& node, const Slots& slots) {
    std::vector<FluentTemplate> out;
    if (!node) return out;
    file_.require_map(node, "fluents");
    for (const auto& e : node) {
      FluentTemplate f{atom(e.first, "fluent"), expression(e.second, e.first.Scalar())};
      check_atom(e.first, f.fluent, true, slots);
      check_expression(e.second, f.value, slots);
      out.push_back(std::move(f));
    }
    return out;
  }

  Slots constant_slots() const {
    Slots s;
    for (const auto& [name, value] : app_.constants) s.numbers.insert(name);
    return s;
  }

  void check_type_exists(const YAML::Node& at, const std::string& type, std::string_view what) {
    const pddl::Domain& d = app_.planning->domain;
    if (type == "object" || std::ranges::any_of(d.types, [&](const auto& t) { return t.name == type; })) return;
    std::vector<std::string> known;
    for (const auto& t : d.types) known.push_back(t.name);
    file_.fail(at,
               fmt::format("{}: the domain {} has no type '{}' (its types: {})", what, d.name, type, joined(known)));
  }

  void read_planning(const YAML::Node& p) {
    file_.require_map(p, "planning");
    file_.reject_unknown_keys(p,
                              {"domain", "robot", "places", "at", "facts", "fluents", "at_limits", "metric",
                               "spare_time", "actions", "measured_drain"},
                              "planning");
    PlanningModel m;
    m.domain_file = file_.resolve(file_.get<std::string>(p, "domain", "the PDDL domain file, relative to this file"));
    std::string text;
    try {
      text = read_(m.domain_file);
    } catch (const FileError& e) {
      file_.fail(p["domain"], fmt::format("domain: {}", e.what()));
    }
    try {
      m.domain = pddl::parse_domain(text, m.domain_file.string());
    } catch (const std::exception& e) {
      file_.fail(p["domain"], fmt::format("domain: {}", e.what()));
    }
    app_.planning = std::move(m);
    PlanningModel& model = *app_.planning;

    const YAML::Node robot = p["robot"];
    if (!robot) file_.fail(p, "planning: missing field 'robot' ({object: r, type: robot})");
    file_.require_map(robot, "robot");
    file_.reject_unknown_keys(robot, {"object", "type"}, "robot");
    model.robot_object = file_.get<std::string>(robot, "object", "the robot's object name in the problem");
    model.robot_type = file_.get<std::string>(robot, "type", "the robot's PDDL type");
    check_type_exists(robot["type"], model.robot_type, "robot");

    const YAML::Node places = p["places"];
    if (!places) file_.fail(p, "planning: missing field 'places' ({type: waypoint, distance: distance})");
    file_.require_map(places, "places");
    file_.reject_unknown_keys(places, {"type", "distance", "dock", "to_dock"}, "places");
    model.place_type = file_.get<std::string>(places, "type", "the places' PDDL type");
    check_type_exists(places["type"], model.place_type, "places");
    model.distance = file_.get<std::string>(places, "distance", "the function of the distance between two places");
    const auto& functions = model.domain.functions;
    const auto distance = std::ranges::find(functions, model.distance, &pddl::Skeleton::name);
    if (distance == functions.end() || distance->parameters.size() != 2)
      file_.fail(places["distance"], fmt::format("places: the domain {} has no function '{}' of two places",
                                                 model.domain.name, model.distance));
    model.dock_is_place = file_.get_or<bool>(places, "dock", false, "true or false (the dock a place, named dock)");
    if (const YAML::Node to_dock = places["to_dock"]) {
      model.to_dock = file_.as<std::string>(to_dock, "to_dock", "the function of the metres from a place to the dock");
      const auto f = std::ranges::find(functions, *model.to_dock, &pddl::Skeleton::name);
      if (f == functions.end() || f->parameters.size() != 1 || f->parameters[0].type != model.place_type)
        file_.fail(to_dock, fmt::format("places: the domain {} has no function '{}' of one place", model.domain.name,
                                        *model.to_dock));
      if (!model.dock_is_place) file_.fail(to_dock, "places: to_dock needs the dock as a place (dock: true)");
    }

    Slots robot_slots = constant_slots();
    robot_slots.names = {"robot", "place"};
    if (!p["at"]) file_.fail(p, "planning: missing field 'at' (the robot at a place, as (at {robot} {place}))");
    model.at = atom(p["at"], "at");
    check_atom(p["at"], model.at, false, robot_slots);
    robot_slots.names.erase("place");
    model.facts = atoms(p["facts"], "facts");
    for (std::size_t i = 0; i < model.facts.size(); ++i) check_atom(p["facts"][i], model.facts[i], false, robot_slots);
    robot_slots.numbers.insert({"speed", "battery"});
    model.fluents = fluents(p["fluents"], robot_slots);
    model.at_limits = fluents(p["at_limits"], robot_slots);
    if (const YAML::Node metric = p["metric"]) model.metric = read_metric(metric);
    if (const YAML::Node spare = p["spare_time"]) model.spare_time = spare_time(spare, robot_slots);
    if (const YAML::Node drain = p["measured_drain"]) {
      model.measured_drain = file_.as<std::string>(drain, "measured_drain", "the name of a constant");
      if (const Slots constants = constant_slots(); !constants.numbers.contains(*model.measured_drain))
        file_.fail(drain, fmt::format("measured_drain: no constant '{}' (the constants: {})", *model.measured_drain,
                                      joined({constants.numbers.begin(), constants.numbers.end()})));
    }
  }

  std::vector<SpareTimeGoal> spare_time(const YAML::Node& node, const Slots& slots) {
    if (!node.IsSequence()) file_.fail(node, "spare_time: expected a list of {goal: [atoms], worth: expression}");
    std::vector<SpareTimeGoal> out;
    for (const auto& e : node) {
      file_.require_map(e, "spare_time");
      file_.reject_unknown_keys(e, {"goal", "worth"}, "spare_time");
      if (!e["goal"] || !e["worth"])
        file_.fail(e, "spare_time: expected goal (a list of atoms) and worth (tried while above zero)");
      SpareTimeGoal g{atoms(e["goal"], "goal"), expression(e["worth"], "worth")};
      if (g.goal.empty()) file_.fail(e["goal"], "goal: expected at least one atom");
      for (std::size_t i = 0; i < g.goal.size(); ++i) check_atom(e["goal"][i], g.goal[i], false, slots);
      check_expression(e["worth"], g.worth, slots);
      out.push_back(std::move(g));
    }
    return out;
  }

  // The metric as a problem writes it; the PDDL reader checks it.
  pddl::Metric read_metric(const YAML::Node& node) {
    const auto text = file_.as<std::string>(node, "metric", "a PDDL metric such as minimize (total-time)");
    const PlanningModel& m = *app_.planning;
    const std::string problem = fmt::format(
        "(define (problem metric) (:domain {}) (:objects) (:init) (:goal (and)) (:metric {}))", m.domain.name, text);
    try {
      auto parsed = pddl::parse_problem(problem, "metric", m.domain);
      if (!parsed.metric) file_.fail(node, "metric: expected minimize or maximize and an expression");
      return *parsed.metric;
    } catch (const FileError&) {
      throw;
    } catch (const std::exception& e) {
      file_.fail(node, fmt::format("metric: {}", e.what()));
    }
  }

  static std::optional<ParamKind> kind_named(std::string_view name) {
    for (ParamKind k : {ParamKind::Waypoint, ParamKind::Point, ParamKind::Time, ParamKind::Interval, ParamKind::Number,
                        ParamKind::Text})
      if (to_string(k) == name) return k;
    if (name == "interval") return ParamKind::Interval;
    return std::nullopt;
  }

  void read_type(const YAML::Node& key, const YAML::Node& node) {
    TaskType t;
    t.info.name = key.Scalar();
    t.line = key.Mark().line + 1;
    if (app_.find(t.info.name) != nullptr)
      file_.fail(key, fmt::format("task type '{}' is declared twice", t.info.name));
    file_.require_map(node, t.info.name);
    file_.reject_unknown_keys(node, {"letter", "description", "params", "period", "recipe", "planning"}, t.info.name);
    t.info.letter = file_.get<std::string>(node, "letter", "its letter in traces, as G for Guard");
    // Trace rows show a task by its letter: one letter each, told apart.
    if (t.info.letter.size() != 1 || std::isalpha(static_cast<unsigned char>(t.info.letter[0])) == 0)
      file_.fail(node["letter"], fmt::format("letter: expected one letter, as G for Guard, got '{}'", t.info.letter));
    for (const TaskType& other : app_.types)
      if (other.info.letter == t.info.letter)
        file_.fail(node["letter"], fmt::format("letter: '{}' is {}'s already", t.info.letter, other.info.name));
    t.info.description = file_.get_or<std::string>(node, "description", "", "a sentence");
    if (const YAML::Node params = node["params"]) {
      file_.require_map(params, "params");
      for (const auto& e : params) {
        ParamSpec spec;
        spec.name = e.first.Scalar();
        if (is_framework_param(spec.name))
          file_.fail(e.first, fmt::format("params: '{}' is the framework's own parameter of every task", spec.name));
        file_.require_map(e.second, spec.name);
        file_.reject_unknown_keys(e.second, {"kind", "shown", "required"}, spec.name);
        const auto kind_text =
            file_.get<std::string>(e.second, "kind", "waypoint, point, time, duration, number or text");
        const auto kind = kind_named(kind_text);
        if (!kind)
          file_.fail(e.second["kind"], fmt::format("{}: unknown kind '{}' (expected waypoint, point, time, duration, "
                                                   "number or text)",
                                                   spec.name, kind_text));
        spec.kind = *kind;
        spec.shown_in_trace = file_.get_or<bool>(e.second, "shown", false, "true or false");
        spec.required = file_.get_or<bool>(e.second, "required", true, "true or false");
        t.info.params.push_back(std::move(spec));
      }
    }
    const auto param = [&](const std::string& name) {
      const auto it = std::ranges::find(t.info.params, name, &ParamSpec::name);
      return it == t.info.params.end() ? nullptr : &*it;
    };
    const auto param_of_kind = [&](const YAML::Node& at, const std::string& name, ParamKind kind) {
      const ParamSpec* p = param(name);
      if (p == nullptr || p->kind != kind)
        file_.fail(at, fmt::format("'{}' is not a {} parameter of {}", name, to_string(kind), t.info.name));
    };
    if (const YAML::Node period = node["period"]) {
      file_.require_map(period, "period");
      file_.reject_unknown_keys(period, {"start", "duration"}, "period");
      t.period = Period{file_.get<std::string>(period, "start", "a time parameter"),
                        file_.get<std::string>(period, "duration", "a duration parameter")};
      param_of_kind(period["start"], t.period->start, ParamKind::Time);
      param_of_kind(period["duration"], t.period->duration, ParamKind::Interval);
    }
    read_recipe(node["recipe"], node, t, param_of_kind);
    if (t.recipe.size() > 1) t.info.params.push_back({"stage", ParamKind::Text, false, false});
    t.info.params.push_back({"request", ParamKind::Text, false, false});
    t.info.params.push_back({"priority", ParamKind::Number, false, false});
    if (const YAML::Node planning = node["planning"]) {
      if (!app_.planning)
        file_.fail(planning,
                   fmt::format("{}: planning: the file has no planning model (a top-level 'planning')", t.info.name));
      t.planning = read_task_planning(planning, t);
    }
    app_.types.push_back(std::move(t));
  }

  template <class CheckParam>
  void read_recipe(const YAML::Node& recipe, const YAML::Node& type_node, TaskType& t,
                   const CheckParam& param_of_kind) {
    if (!recipe) file_.fail(type_node, fmt::format("{}: missing field 'recipe' (the stages that do it)", t.info.name));
    if (!recipe.IsSequence() || recipe.size() == 0)
      file_.fail(recipe,
                 fmt::format("{}: recipe: expected a list of stages, as - {{at: area, stay: period}}", t.info.name));
    for (const auto& s : recipe) {
      file_.require_map(s, "stage");
      file_.reject_unknown_keys(s, {"stage", "at", "stay", "opens", "closes"}, "stage");
      Stage stage;
      stage.name = file_.get_or<std::string>(s, "stage", "", "the stage's name");
      if (recipe.size() > 1 && stage.name.empty())
        file_.fail(s, fmt::format("{}: a recipe of several stages names each ('stage: get')", t.info.name));
      if (!stage.name.empty() && t.stage(stage.name) != nullptr)
        file_.fail(s, fmt::format("{}: stage '{}' is named twice", t.info.name, stage.name));
      stage.place = file_.get<std::string>(s, "at", "a waypoint parameter of the task");
      param_of_kind(s["at"], stage.place, ParamKind::Waypoint);
      const YAML::Node stay = s["stay"];
      if (!stay) file_.fail(s, "stage: missing field 'stay' (seconds, an expression, or period)");
      const auto text = file_.as<std::string>(stay, "stay", "seconds, an expression, or period");
      if (text == "period") {
        if (!t.period) file_.fail(stay, fmt::format("stay: period: {} declares no period", t.info.name));
        stage.stay.kind = StayRule::Kind::Period;
      } else {
        stage.stay.seconds = expression(stay, "stay");
        check_expression(stay, stage.stay.seconds, constant_slots());
      }
      for (const char* key : {"opens", "closes"}) {
        if (!s[key]) continue;
        if (stage.stay.kind == StayRule::Kind::Period)
          file_.fail(s[key], fmt::format("{}: a stay through the period takes its times from the period", key));
        const auto time = file_.as<std::string>(s[key], key, "a time parameter of the task");
        param_of_kind(s[key], time, ParamKind::Time);
        (std::string_view{key} == "opens" ? stage.opens : stage.closes) = time;
      }
      t.recipe.push_back(std::move(stage));
    }
  }

  Slots task_slots(const TaskType& t) const {
    Slots s = constant_slots();
    s.names = {"id", "robot"};
    s.numbers.insert("now");
    // Only the required parameters: a template has a value for every slot.
    for (const ParamSpec& p : t.info.params) {
      if (!p.required) continue;
      if (p.kind == ParamKind::Waypoint || p.kind == ParamKind::Text) s.names.insert(p.name);
      if (p.kind == ParamKind::Time || p.kind == ParamKind::Interval || p.kind == ParamKind::Number)
        s.numbers.insert(p.name);
    }
    return s;
  }

  TaskPlanning read_task_planning(const YAML::Node& node, const TaskType& t) {
    file_.require_map(node, "planning");
    file_.reject_unknown_keys(
        node,
        {"object", "priority", "facts", "fluents", "window", "goal", "stages", "under_way", "combine_overlapping"},
        "planning");
    TaskPlanning p;
    p.object_type = file_.get<std::string>(node, "object", "the PDDL type of the task's object");
    check_type_exists(node["object"], p.object_type, "object");
    p.priority = file_.get_or<double>(node, "priority", 1.0, "a number");
    const Slots slots = task_slots(t);
    const auto checked_atoms = [&](const YAML::Node& list, std::string_view what) {
      auto out = atoms(list, what);
      for (std::size_t i = 0; i < out.size(); ++i) check_atom(list[i], out[i], false, slots);
      return out;
    };
    p.facts = checked_atoms(node["facts"], "facts");
    p.fluents = fluents(node["fluents"], slots);
    p.goal = checked_atoms(node["goal"], "goal");
    if (p.goal.empty())
      file_.fail(node, fmt::format("{}: planning: missing field 'goal' (what done means)", t.info.name));
    if (const YAML::Node w = node["window"]) {
      file_.require_map(w, "window");
      file_.reject_unknown_keys(w, {"holds", "opens", "closes"}, "window");
      for (const char* key : {"holds", "opens", "closes"})
        if (!w[key]) file_.fail(w, fmt::format("window: missing field '{}'", key));
      p.window = Window{atom(w["holds"], "holds"), expression(w["opens"], "opens"), expression(w["closes"], "closes")};
      check_atom(w["holds"], p.window->holds, false, slots);
      check_expression(w["opens"], p.window->opens, slots);
      check_expression(w["closes"], p.window->closes, slots);
    }
    if (const YAML::Node stages = node["stages"]) {
      file_.require_map(stages, "stages");
      for (const auto& e : stages) {
        const std::string name = e.first.Scalar();
        if (t.stage(name) == nullptr || name.empty())
          file_.fail(e.first, fmt::format("stages: {} has no stage '{}' in its recipe", t.info.name, name));
        file_.require_map(e.second, name);
        file_.reject_unknown_keys(e.second, {"facts", "robot_not", "robot_adds", "one_at_a_time"}, name);
        StagePlanning s;
        s.facts = checked_atoms(e.second["facts"], "facts");
        s.robot_not = checked_atoms(e.second["robot_not"], "robot_not");
        s.robot_adds = fluents(e.second["robot_adds"], slots);
        s.one_at_a_time = file_.get_or<bool>(e.second, "one_at_a_time", false, "true or false");
        p.stages[name] = std::move(s);
      }
    }
    if (const YAML::Node u = node["under_way"]) {
      file_.require_map(u, "under_way");
      file_.reject_unknown_keys(u, {"opens", "fluents"}, "under_way");
      UnderWay under_way;
      if (u["opens"]) {
        under_way.opens = expression(u["opens"], "opens");
        check_expression(u["opens"], *under_way.opens, slots);
      }
      under_way.fluents = fluents(u["fluents"], slots);
      p.under_way = std::move(under_way);
    }
    p.combine_overlapping = file_.get_or<bool>(node, "combine_overlapping", false, "true or false");
    if (p.combine_overlapping && (!t.period || t.recipe.size() != 1))
      file_.fail(node["combine_overlapping"],
                 fmt::format("combine_overlapping: {} needs a period and a recipe of one stage", t.info.name));
    return p;
  }

  // Every action of the domain has a meaning for the robot, in terms of its
  // own parameters.
  void check_actions(const YAML::Node& planning) {
    PlanningModel& m = *app_.planning;
    const YAML::Node actions = planning["actions"];
    if (!actions) file_.fail(planning, "planning: missing field 'actions' (what each action of the domain means)");
    file_.require_map(actions, "actions");
    for (const auto& e : actions) {
      const std::string name = e.first.Scalar();
      const auto action = std::ranges::find(m.domain.actions, name, &pddl::Action::name);
      if (action == m.domain.actions.end())
        file_.fail(e.first, fmt::format("actions: the domain {} has no action '{}'", m.domain.name, name));
      file_.require_map(e.second, name);
      file_.reject_unknown_keys(e.second, {"move", "at", "task", "until", "hold"}, name);
      const auto argument = [&](const char* key) -> std::size_t {
        const YAML::Node n = e.second[key];
        const auto text = file_.as<std::string>(n, key, "one of the action's parameters, as ?to");
        const auto it = std::ranges::find(action->parameters, text, &pddl::TypedName::name);
        if (it == action->parameters.end()) {
          std::vector<std::string> known;
          for (const auto& p : action->parameters) known.push_back(p.name);
          file_.fail(
              n, fmt::format("{}: '{}' is not a parameter of {} (its parameters: {})", key, text, name, joined(known)));
        }
        return static_cast<std::size_t>(it - action->parameters.begin());
      };
      ActionMeaning meaning;
      meaning.action = name;
      if (e.second["move"]) {
        meaning.role = ActionMeaning::Role::Move;
        meaning.place = argument("move");
        for (const char* key : {"at", "task", "until", "hold"})
          if (e.second[key]) file_.fail(e.second[key], fmt::format("{}: a move takes no '{}'", name, key));
      } else if (e.second["at"] && !e.second["task"]) {
        // The robot on its own: it stands still there for the planned time.
        meaning.place = argument("at");
        meaning.role = ActionMeaning::Role::Stay;
        meaning.hold = true;
        for (const char* key : {"until", "hold"})
          if (e.second[key])
            file_.fail(e.second[key], fmt::format("{}: '{}' needs a task (task: ?object); without one the robot "
                                                  "stays for the action's planned duration",
                                                  name, key));
      } else if (e.second["at"]) {
        meaning.place = argument("at");
        meaning.role = ActionMeaning::Role::AtTask;
        meaning.task = argument("task");
        const std::string& object_type = action->parameters[*meaning.task].type;
        const auto type = std::ranges::find_if(
            app_.types, [&](const TaskType& t) { return t.planning && t.planning->object_type == object_type; });
        if (type == app_.types.end())
          file_.fail(e.second["task"],
                     fmt::format("{}: task: no task type plans with objects of type '{}'", name, object_type));
        if (e.second["until"]) {
          meaning.until = file_.as<std::string>(e.second["until"], "until", "a stage of the task's recipe");
          if (type->stage(*meaning.until) == nullptr || meaning.until->empty())
            file_.fail(e.second["until"],
                       fmt::format("until: {} has no stage '{}' in its recipe", type->info.name, *meaning.until));
        }
        meaning.hold = file_.get_or<bool>(e.second, "hold", false, "true or false");
      } else {
        file_.fail(e.second,
                   fmt::format("{}: expected move: ?place, or at: ?place with or without task: ?object", name));
      }
      m.actions.push_back(std::move(meaning));
    }
    for (const auto& a : m.domain.actions)
      if (m.meaning_of(a.name) == nullptr)
        file_.fail(actions, fmt::format("actions: the domain's action '{}' has no meaning for the robot (expected "
                                        "move, or at with or without a task)",
                                        a.name));
  }

  YamlFile file_;
  const ReadFile& read_;
  Application app_;
};

}  // namespace

Application load_application(const std::filesystem::path& file, std::string_view text, const ReadFile& read) {
  return ApplicationReader{file, text, read}.read();
}

Application load_application(const std::filesystem::path& file) {
  return load_application(file, read_text_file(file), [](const std::filesystem::path& p) { return read_text_file(p); });
}

}  // namespace mba::app
