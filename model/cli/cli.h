// The gfxsim command line: one function per subcommand, each adding itself
// to the CLI11 app. A subcommand's callback stores its exit status in
// `status`: 0 success, 2 bad input (trace, config, command line), 1 anything
// else (an output that could not be written).
#pragma once

#include <CLI/CLI.hpp>

namespace gfx::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;

void add_run_command(CLI::App& app, int& status);
void add_trace_command(CLI::App& app, int& status);
void add_gen_command(CLI::App& app, int& status);
void add_config_command(CLI::App& app, int& status);
void add_compare_command(CLI::App& app, int& status);

}  // namespace gfx::cli
