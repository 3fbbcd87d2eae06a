#pragma once
// Controller gains from a list of numbers (--gains, a CSV row): KP,KI,KD for a PID (lambda = mu = 1),
// KP,KI,KD,LAMBDA,MU for a FOPID. Throws UsageError naming `what` on a wrong count or bad values.
#include <CLI/CLI.hpp>

#include <string>
#include <string_view>
#include <vector>

#include "host/design/controller.hpp"

namespace fopid::cli {

// --controller pid|fopid, the structure the gains are read for (default: what `controller` holds).
void add_controller_option(CLI::App* cmd, std::string& controller);

design::FopidGains gains_from(const std::vector<double>& values, design::ControllerKind kind, std::string_view what);

}  // namespace fopid::cli
