// `mba tasks`: the task types a run knows; `mba app check FILE`: an
// application file read and checked as a run would.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <memory>

#include "application/application_file.hpp"
#include "application/paper_application.hpp"
#include "commands.hpp"
#include "io/file_error.hpp"
#include "motivations/framework_tasks.hpp"

namespace mba::cli {
namespace {

void print_types(const TaskTypeRegistry& types) {
  fmt::print("{:<7} {:<16} {:<64} {}\n", "letter", "name", "parameters (* shown in traces, [optional])",
             "what, and who submits it");
  for (const auto& t : types.all()) {
    std::string params;
    for (const auto& p : t.params) {
      params += fmt::format("{}{}{}:{}{}", params.empty() ? "" : ", ", p.required ? "" : "[", p.name, to_string(p.kind),
                            p.shown_in_trace ? "*" : "");
      if (!p.required) params += "]";
    }
    fmt::print("{:<7} {:<16} {:<64} {}{}\n", t.letter, t.name, params.empty() ? "-" : params, t.description,
               t.in_trace ? "" : " [not in traces]");
  }
}

std::string stay_of(const app::Stage& s) {
  switch (s.stay.kind) {
    case app::StayRule::Kind::Period: return "through its period";
    case app::StayRule::Kind::Seconds: break;
  }
  std::string out = fmt::format("{} s", s.stay.seconds.text());
  if (s.opens) out += fmt::format(" from {}", *s.opens);
  if (s.closes) out += fmt::format(", over by {}", *s.closes);
  return out;
}

// What the application's `architecture:` gives; the rest is the paper's robot.
void print_architecture(const app::Application& a) {
  if (!a.architecture) {
    fmt::print("  parts: the paper's robot\n");
    return;
  }
  const auto& parts = *a.architecture;
  const auto list = [](const auto& given) {
    return given ? fmt::format("{}", fmt::join(given->value, ", ")) : std::string{"the paper's"};
  };
  fmt::print("  motivations: {}\n  behaviors: {}\n  subsumption order: {}\n", list(parts.motivations),
             list(parts.behaviors), list(parts.order));
  if (!parts.snow) return;
  std::string bindings;
  for (const auto& [type, behavior] : parts.snow->value)
    bindings += fmt::format("{}{} -> {}", bindings.empty() ? "" : ", ", type, behavior);
  fmt::print("  SNOW: {}\n", bindings);
}

void print_application(const app::Application& a) {
  fmt::print("application {} ({}): {}\n", a.name, a.file.string(), a.description);
  print_architecture(a);
  for (const app::TaskType& t : a.types) {
    std::string recipe;
    for (const app::Stage& s : t.recipe)
      recipe += fmt::format("{}{}{}go to {}, stay {}", recipe.empty() ? "" : "; ", s.name, s.name.empty() ? "" : ": ",
                            s.place, stay_of(s));
    fmt::print("  {} ({}): {}\n", t.info.name, t.info.letter, recipe);
    if (t.planning)
      fmt::print("    plans as a {} (priority {}{}): goal {}\n", t.planning->object_type, t.planning->priority,
                 t.planning->window ? ", with a window" : "", t.planning->goal.front().text());
  }
  if (!a.planning) {
    fmt::print("  no planning model: the planner cannot be switched on\n");
    return;
  }
  fmt::print("  domain {} ({}), {} actions:\n", a.planning->domain.name, a.planning->domain_file.string(),
             a.planning->actions.size());
  for (const app::ActionMeaning& m : a.planning->actions) {
    const auto& params = std::ranges::find(a.planning->domain.actions, m.action, &pddl::Action::name)->parameters;
    const std::string place = params[m.place].name;
    switch (m.role) {
      case app::ActionMeaning::Role::Move: fmt::print("    {}: go to {}\n", m.action, place); break;
      case app::ActionMeaning::Role::AtTask:
        fmt::print("    {}: at {}, the task {} does {}{}\n", m.action, place, params[*m.task].name,
                   m.until ? "its stage " + *m.until : std::string{"the rest"},
                   m.hold ? " (Plan holds the robot there)" : "");
        break;
      case app::ActionMeaning::Role::Stay:
        fmt::print("    {}: at {}, the robot stands still for the planned duration\n", m.action, place);
        break;
    }
  }
}

}  // namespace

void add_app_commands(CLI::App& app, int& exit_status) {
  // The options live as long as the callbacks that read them.
  const auto tasks_app = std::make_shared<std::string>();
  CLI::App* tasks_cmd = app.add_subcommand("tasks", "Print the task types a run knows: letters, names, parameters");
  tasks_cmd->add_option("--app", *tasks_app, "An application file (default: the paper's, built in)");
  tasks_cmd->callback([&exit_status, tasks_app] {
    try {
      TaskTypeRegistry types;
      tasks::register_tasks(types, app::application_or_paper(*tasks_app));
      print_types(types);
      exit_status = 0;
    } catch (const FileError& e) {
      fmt::print(stderr, "mba tasks: {}\n", e.what());
      exit_status = 2;
    }
  });

  CLI::App* app_cmd = app.add_subcommand("app", "Application files: the task types, recipes and planning model");
  app_cmd->require_subcommand(1);
  const auto check_file = std::make_shared<std::string>();
  CLI::App* check = app_cmd->add_subcommand(
      "check",
      "Read and check an application file as a run would: every key known, every parameter of a known kind, every "
      "recipe's places parameters of the task, every template's predicate or function in the domain with its arity, "
      "every slot one the task has, every action of the domain given a meaning. Prints what it declares; exit 0 when "
      "it is sound, 2 with file:line and what was expected when not");
  check->add_option("FILE", *check_file, "The application file (YAML)")->required()->check(CLI::ExistingFile);
  check->callback([&exit_status, check_file] {
    try {
      const app::Application a = app::load_application(*check_file);
      TaskTypeRegistry types;
      tasks::register_tasks(types, a);
      print_application(a);
      fmt::print("{}: sound\n", *check_file);
      exit_status = 0;
    } catch (const FileError& e) {
      fmt::print(stderr, "mba app check: {}\n", e.what());
      exit_status = 2;
    }
  });
}

}  // namespace mba::cli
