#include "hil/runner/controller_spec.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>

#include "firmware/app/app_flags.hpp"

namespace fopid::hil {

bool parse_controller_args(const std::vector<std::string>& args, bool realtime, ControllerSpec& out, std::string& error) {
  ControllerSpec spec;
  spec.args = args;
  spec.app.realtime = realtime;
  CLI::App cli{"controller arguments"};
  fw::add_app_flags(cli, spec.app);
  cli.add_option("--idle-step-ms", spec.idle_step_ms, "lockstep: step anyway after this much silence, ms (0: never)")
      ->check(CLI::Range(0, 60000));
  // CLI11 takes the arguments last first.
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  try {
    cli.parse(reversed);
  } catch (const CLI::ParseError& e) {
    error = std::string("controller.args: ") + e.what();
    return false;
  }
  if (!realtime && spec.app.overrun_budget_us >= 0) {
    error = "controller.args: --overrun-budget-us applies to realtime scenarios only";
    return false;
  }
  out = std::move(spec);
  return true;
}

}  // namespace fopid::hil
