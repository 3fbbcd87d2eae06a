// fopid-tune simulate: the deployed loop in the time domain (realize::simulate_deployed): the
// runtime on the quantised coefficients, the exact-ZOH plant, the delay, the limits and the DBC's
// signal quantisation. Writes trace.csv; the reference for SIL runs over vcan.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "host/cli/approx_args.hpp"
#include "common/hosted/atomic_file.hpp"
#include "host/cli/commands.hpp"
#include "host/cli/discrete_options.hpp"
#include "host/cli/gains_arg.hpp"
#include "host/cli/output_format.hpp"
#include "host/cli/usage_error.hpp"
#include "host/design/input_error.hpp"
#include "host/realize/deployed_sim.hpp"
#include "host/realize/evaluate_discrete.hpp"

namespace fopid::cli {
namespace {

struct SimulateArgs {
  std::string controller = "fopid";
  std::string gains;
  int order = 5;
  std::string band = "0.01,1000";
  std::string plant_file;
  DiscreteArgs discrete{.realization = "float32", .error_fs = 1.0, .command_fs = 5.0, .limits = "-5,5"};
  double duration_s = 3.0;
  double initial_pu = 0.0;
  std::vector<std::string> steps{"0.1:1"};
  double setpoint_rate_pu_s = 0.0;
  std::string field_limits = "-5,5";
  bool no_dbc = false;
  std::string out;
};

std::vector<realize::SetpointStep> parse_steps(const std::vector<std::string>& items) {
  std::vector<realize::SetpointStep> out;
  for (const auto& it : items) {
    const auto colon = it.find(':');
    if (colon == std::string::npos) throw UsageError(fmt::format("--step '{}': expected T:VALUE (s:pu)", it));
    const double t = parse_number(it.substr(0, colon), "--step time");
    const double v = parse_number(it.substr(colon + 1), "--step value");
    if (t < 0.0) throw UsageError(fmt::format("--step '{}': time must be >= 0", it));
    out.push_back({t, v});
  }
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.at_s < b.at_s; });
  return out;
}

void run(const SimulateArgs& a) {
  const auto kind = a.controller == "pid" ? design::ControllerKind::pid : design::ControllerKind::fopid;
  if (a.gains.empty()) throw UsageError("--gains is required");
  const design::FopidGains g = gains_from(parse_number_list(a.gains, "--gains"), kind, "--gains");
  design::EvalOptions eo;
  eo.approx = approx_from_args(design::Approx::oustaloup, a.order, a.band);
  eo.stability = false;
  realize::DiscreteOptions d = to_discrete_options(a.discrete);
  d.accuracy = false;
  if (d.realization == realize::Realization::q31) {
    throw UsageError("--realization q31: simulate runs float32 and float64; Q31 is checked bit-exactly in PIL");
  }
  const design::AvrPlantParams plant = a.plant_file.empty() ? design::AvrPlantParams{} : design::load_plant(a.plant_file);

  realize::DeployedSimOptions so;
  so.duration_s = a.duration_s;
  so.initial_setpoint_pu = a.initial_pu;
  so.steps = parse_steps(a.steps);
  if (!std::isfinite(a.setpoint_rate_pu_s) || a.setpoint_rate_pu_s < 0.0) throw UsageError("--setpoint-rate must be >= 0");
  so.setpoint_rate_pu_s = a.setpoint_rate_pu_s;
  so.delay_samples = d.delay_samples;
  so.dbc_quantisation = !a.no_dbc;
  const auto fl = parse_number_list(a.field_limits, "--field-limits");
  if (fl.size() != 2) throw UsageError("--field-limits needs MIN,MAX");
  so.field_min_pu = fl[0];
  so.field_max_pu = fl[1];
  if (a.out.empty()) throw UsageError("--out FILE is required");

  const realize::DiscreteEvaluation ev = realize::evaluate_discrete(g, plant, eo, d);
  const auto trace = realize::simulate_deployed(ev.quantized, plant, so);
  std::string csv = "t_s,setpoint_pu,terminal_voltage_pu,measured_pu,field_cmd_pu,applied_field_pu\n";
  for (const auto& r : trace) {
    csv += fmt::format("{:.6f},{},{},{},{},{}\n", r.t_s, r.setpoint_pu, r.terminal_voltage_pu, r.measured_pu,
                       r.field_cmd_pu, r.applied_field_pu);
  }
  hosted::write_file_atomically(a.out, csv);
}

}  // namespace

void register_simulate(CLI::App* cmd) {
  const auto args = std::make_shared<SimulateArgs>();
  add_controller_option(cmd, args->controller);
  cmd->add_option("--gains", args->gains, "KP,KI,KD (pid) or KP,KI,KD,LAMBDA,MU (fopid)")->required();
  cmd->add_option("--order", args->order, "Oustaloup order N: 2N+1 zero/pole pairs")->capture_default_str();
  cmd->add_option("--band", args->band, "approximation band WB,WH in rad/s")->capture_default_str();
  cmd->add_option("--plant", args->plant_file, "plant JSON (default: the paper's AVR plant)");
  add_discrete_options(cmd, args->discrete);
  cmd->add_option("--duration", args->duration_s, "simulated time in s")->capture_default_str();
  cmd->add_option("--initial", args->initial_pu, "set-point before the first step, pu")->capture_default_str();
  cmd->add_option("--step", args->steps, "set-point steps T:VALUE (s:pu), repeatable")->capture_default_str();
  cmd->add_option("--setpoint-rate", args->setpoint_rate_pu_s,
                  "set-point rate limit in pu/s as in the controller application (0: none)")
      ->capture_default_str();
  cmd->add_option("--field-limits", args->field_limits, "exciter field-voltage limits MIN,MAX in pu (plant side)")
      ->capture_default_str();
  cmd->add_flag("--no-dbc", args->no_dbc, "no CAN signal quantisation of measurement and command");
  cmd->add_option("--out", args->out, "trace CSV to write (atomically)")->required();
  cmd->footer("Exit codes: 0 ok, 2 bad input (message on stderr, nothing on stdout), 1 internal error.");
  cmd->callback([args] { run(*args); });
}

}  // namespace fopid::cli
