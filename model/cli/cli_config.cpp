#include <iostream>

#include "cli.h"
#include "config.h"

namespace gfx::cli {

void add_config_command(CLI::App& app, int& status) {
  auto* cmd = app.add_subcommand("config", "configuration keys");
  cmd->require_subcommand(1);
  auto* dump = cmd->add_subcommand("dump", "print every key with its default, range, unit and description");
  dump->callback([&status] {
    std::cout << Config::describe();
    status = kExitOk;
  });
}

}  // namespace gfx::cli
