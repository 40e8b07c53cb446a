#pragma once

#include <CLI/CLI.hpp>

namespace mba::cli {

// Each add_*_command registers a subcommand; its callback runs it and writes
// the status main() returns into `exit_status`.
void add_demo_command(CLI::App& app, int& exit_status);
void add_map_command(CLI::App& app, int& exit_status);
void add_run_command(CLI::App& app, int& exit_status);
void add_render_command(CLI::App& app, int& exit_status);
void add_plan_command(CLI::App& app, int& exit_status);  // plan and validate
void add_compare_command(CLI::App& app, int& exit_status);
void add_echo_command(CLI::App& app, int& exit_status);
void add_sim_command(CLI::App& app, int& exit_status);
void add_eval_command(CLI::App& app, int& exit_status);
void add_planner_command(CLI::App& app, int& exit_status);  // planner serve
void add_request_command(CLI::App& app, int& exit_status);
void add_app_commands(CLI::App& app, int& exit_status);  // tasks, app check
void add_settings_command(CLI::App& app, int& exit_status);

}  // namespace mba::cli
