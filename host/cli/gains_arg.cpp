#include "host/cli/gains_arg.hpp"

#include <fmt/format.h>

#include "host/cli/usage_error.hpp"
#include "host/design/input_error.hpp"

namespace fopid::cli {

void add_controller_option(CLI::App* cmd, std::string& controller) {
  cmd->add_option("--controller", controller, "controller structure")
      ->check(CLI::IsMember({"pid", "fopid"}))
      ->capture_default_str();
}

design::FopidGains gains_from(const std::vector<double>& v, design::ControllerKind kind, std::string_view what) {
  const bool pid = kind == design::ControllerKind::pid;
  const std::size_t want = pid ? 3 : 5;
  if (v.size() != want) {
    throw UsageError(fmt::format("{}: {} needs {} values ({}), got {}", what, pid ? "pid" : "fopid", want,
                                 pid ? "KP,KI,KD" : "KP,KI,KD,LAMBDA,MU", v.size()));
  }
  design::FopidGains g{v[0], v[1], v[2], 1.0, 1.0};
  if (!pid) {
    g.lambda = v[3];
    g.mu = v[4];
  }
  try {
    design::validate(g);
  } catch (const design::InputError& e) {
    throw UsageError(fmt::format("{}: {}", what, e.what()));
  }
  return g;
}

}  // namespace fopid::cli
