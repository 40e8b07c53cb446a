// `mba render RUN_DIR`: the pictures of a past run, from its events.jsonl.
#include <fmt/format.h>
#include <memory>

#include "commands.hpp"
#include "io/file_error.hpp"
#include "viz/render.hpp"

namespace mba::cli {

void add_render_command(CLI::App& app, int& exit_status) {
  struct Options {
    std::string dir;
    bool png = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("render", "Draw map.svg and timeline.svg of a run from its events.jsonl");
  cmd->add_option("RUN_DIR", o->dir, "A run's output folder")->required()->check(CLI::ExistingDirectory);
  cmd->add_flag("--png", o->png, "Write map.png and timeline.png too");
  cmd->callback([o, &exit_status] {
    try {
      viz::render_run(o->dir, o->png);
      fmt::print("wrote {0}/map.svg and {0}/timeline.svg{1}\n", o->dir, o->png ? " (and .png)" : "");
      exit_status = 0;
    } catch (const FileError& e) {
      fmt::print(stderr, "mba render: {}\n", e.what());
      exit_status = 2;
    }
  });
}

}  // namespace mba::cli
