// mba: the command-line tool. Each subcommand lives in a file of its own and
// registers itself here.
#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <exception>

#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"MBA: the Motivated Behavioral Architecture, with reactive temporal planning", "mba"};
  app.set_version_flag("--version", std::string{"mba "} + MBA_VERSION);
  app.require_subcommand(1);
  int exit_status = 0;
  mba::cli::add_demo_command(app, exit_status);
  mba::cli::add_map_command(app, exit_status);
  mba::cli::add_run_command(app, exit_status);
  mba::cli::add_render_command(app, exit_status);
  mba::cli::add_plan_command(app, exit_status);
  mba::cli::add_compare_command(app, exit_status);
  mba::cli::add_echo_command(app, exit_status);
  mba::cli::add_sim_command(app, exit_status);
  mba::cli::add_eval_command(app, exit_status);
  mba::cli::add_planner_command(app, exit_status);
  mba::cli::add_request_command(app, exit_status);
  mba::cli::add_app_commands(app, exit_status);
  mba::cli::add_settings_command(app, exit_status);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version end well; anything else is bad input: 2, as
    // every other refusal of what the user gave.
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "mba: {}\n", e.what());
    return 2;
  }
  return exit_status;
}
