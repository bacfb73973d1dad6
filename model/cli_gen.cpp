#include "cli.h"

namespace gfx::cli {

void add_gen_command(CLI::App& app, int& status) {
  auto* cmd = app.add_subcommand("gen", "not yet built");
  cmd->callback([&status] { status = kExitFailure; });
}

}  // namespace gfx::cli
