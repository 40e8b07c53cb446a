// `mba settings SCENARIO`: every setting the scenario's parts declare, with
// its kind, default and help; what `behaviors:` and `motivations:` accept.
#include <fmt/format.h>

#include <memory>
#include <stdexcept>

#include "commands.hpp"
#include "io/file_error.hpp"
#include "scenario/part_settings.hpp"
#include "scenario/scenario_file.hpp"

namespace mba::cli {

namespace {

struct SettingsOptions {
  std::string scenario;
  bool markdown = false;
};

void print_plain(const std::vector<PartSettings>& parts) {
  for (const auto& part : parts) {
    fmt::print("{}: {}: {}\n", part.section, part.part, part.description);
    if (part.settings.empty()) fmt::print("  (no settings)\n");
    for (const auto& s : part.settings)
      fmt::print("  {:<20} {:<24} {:<10} {}\n", s.name, s.kind, s.fallback.is_null() ? "-" : s.fallback.dump(), s.help);
  }
}

}  // namespace

void add_settings_command(CLI::App& app, int& exit_status) {
  const auto o = std::make_shared<SettingsOptions>();
  CLI::App* cmd = app.add_subcommand(
      "settings",
      "List every setting the motivations and behaviors of a scenario's run declare (name, kind, default, help): what "
      "the scenario's `motivations:` and `behaviors:` sections (and `planner:`, Plan's) accept. A key none declares "
      "is refused when the run starts, with its line and the nearest known name");
  cmd->add_option("SCENARIO", o->scenario, "A scenario file: its map and application make the parts")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_flag("--markdown", o->markdown, "As Markdown tables (docs/SCENARIOS.md holds them)");
  cmd->callback([&exit_status, o] {
    try {
      const auto parts = declared_settings(load_scenario(o->scenario));
      if (o->markdown) {
        fmt::print("{}", settings_markdown(parts));
      } else {
        print_plain(parts);
      }
      exit_status = 0;
    } catch (const FileError& e) {
      fmt::print(stderr, "mba settings: {}\n", e.what());
      exit_status = 2;
    } catch (const std::invalid_argument& e) {
      fmt::print(stderr, "mba settings: {}\n", e.what());
      exit_status = 2;
    }
  });
}

}  // namespace mba::cli
