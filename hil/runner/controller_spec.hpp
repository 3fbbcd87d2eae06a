#pragma once
// The controller arguments of a scenario ("controller": {"args": [...]}), typed before anything
// runs: parsed with the application's own flag table (firmware/app/app_flags.hpp), so an unknown
// flag or a value fopid-ctrl would refuse fails the scenario file, and the in-process reference
// configures the application from exactly what fopid-ctrl is given. The runner adds --can,
// --coeffs, --mode, --quiet and --stats itself; a scenario may not set them.
#include <string>
#include <vector>

#include "firmware/app/app_options.hpp"

namespace fopid::hil {

struct ControllerSpec {
  std::vector<std::string> args;  // as written, passed on to fopid-ctrl
  fw::AppOptions app;
  int idle_step_ms = -1;          // --idle-step-ms; -1: not given
};

// False with a message naming the offending argument. `realtime`: the scenario's mode.
bool parse_controller_args(const std::vector<std::string>& args, bool realtime, ControllerSpec& out, std::string& error);

}  // namespace fopid::hil
