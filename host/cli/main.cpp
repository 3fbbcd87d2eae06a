// fopid-tune: FOPID/PID design for the AVR loop. Each subcommand lives in cmd_<name>.cpp.
#include "common/hosted/guarded_main.hpp"
#include "host/cli/commands.hpp"
#include "host/cli/run_app.hpp"

static int program_main(int argc, char** argv) {
  CLI::App app{"fopid-tune: frequency-domain FOPID/PID design for the AVR of a synchronous generator",
               "fopid-tune"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "fopid-tune 0.1.0");
  fopid::cli::register_evaluate(app);
  fopid::cli::register_tune(app);
  fopid::cli::register_study(app);
  fopid::cli::register_emit(app);
  fopid::cli::register_simulate(app);
  return fopid::cli::run_app(app, argc, argv);
}

int main(int argc, char** argv) {
  return fopid::hosted::guarded_main("fopid-tune", [&] { return program_main(argc, argv); });
}
