#include "cli.h"

namespace gfx::cli {

void add_run_command(CLI::App& app, int& status) {
  auto* cmd = app.add_subcommand("run", "not yet built");
  cmd->callback([&status] { status = kExitFailure; });
}

}  // namespace gfx::cli
