#pragma once
// Controller gains from a list of numbers (--gains, a CSV row): KP,KI,KD for a PID (lambda = mu = 1),
// KP,KI,KD,LAMBDA,MU for a FOPID. Throws UsageError naming `what` on a wrong count or bad values.
#include <string_view>
#include <vector>

#include "host/design/controller.hpp"

namespace fopid::cli {

design::FopidGains gains_from(const std::vector<double>& values, design::ControllerKind kind, std::string_view what);

}  // namespace fopid::cli
