// gfxsim: entry point. libsystemc defines main() and calls sc_main.
#include <systemc>

#include <cstdlib>

#include "cli.h"

namespace {
// Runs before libsystemc's main(), which prints its banner unless told not to.
const bool kBannerOff = [] { return ::setenv("SC_COPYRIGHT_MESSAGE", "DISABLE", 0) == 0; }();
}  // namespace

int sc_main(int argc, char* argv[]) {
  CLI::App app{"gfxsim: cycle-approximate graphics hardware simulator"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "gfxsim 0.1");
  int status = gfx::cli::kExitOk;
  gfx::cli::add_run_command(app, status);
  gfx::cli::add_trace_command(app, status);
  gfx::cli::add_gen_command(app, status);
  gfx::cli::add_config_command(app, status);
  gfx::cli::add_compare_command(app, status);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the message and usage hint
    return gfx::cli::kExitBadInput;
  }
  return status;
}
