#include "host/cli/profile_options.hpp"

#include <fmt/format.h>

#include "host/cli/output_format.hpp"
#include "host/cli/usage_error.hpp"

namespace fopid::cli {

ProfileArgs::ProfileArgs() {
  const hosted::DeploymentProfile p;
  ts_s = p.ts_s;
  realization = p.realization;
  method = p.method;
  prewarp_rad_s = p.prewarp_rad_s;
  order = p.order;
  band = fmt::format("{},{}", p.band_wb_rad_s, p.band_wh_rad_s);
  rolloff_rad_s = p.rolloff_rad_s;
  delay_samples = p.delay_samples;
  limits = fmt::format("{},{}", p.limit_min_pu, p.limit_max_pu);
  error_fs = p.error_full_scale_pu;
  command_fs = p.command_full_scale_pu;
  derivative = p.derivative;
}

void add_profile_options(CLI::App* cmd, ProfileArgs& a) {
  a.cmd = cmd;
  const char* group = "Deployment profile (the same defaults in every subcommand; a flag overrides --profile)";
  cmd->add_option("--profile", a.file, "deployment profile JSON (keys as in the emitted JSON's \"profile\")")->group(group);
  cmd->add_option("--ts", a.ts_s, "sample time Ts in seconds")->group(group);
  cmd->add_option("--realization", a.realization,
                  "coefficient and arithmetic format of the deployed controller: float32 (delta-form "
                  "first-order sections, compensated state sums), q31 (Q31 signals, Q62 states, 64-bit "
                  "products, round-to-nearest, saturation) or float64")
      ->check(CLI::IsMember({"float32", "q31", "float64"}))
      ->group(group);
  cmd->add_option("--method", a.method,
                  "discretisation of each real pole/zero: tustin (bilinear, exact at low frequency to "
                  "O((w Ts)^2): measured 0.0013 dB / 0.0025 deg for B1 and C1 below 0.01 pi/Ts) or matched "
                  "(z = exp(-w Ts), DC gain corrected; 0.07 dB / 0.27 deg for C1 at 1 ms, but every pole "
                  "stays positive up to Nyquist)")
      ->check(CLI::IsMember({"tustin", "matched"}))
      ->group(group);
  cmd->add_option("--prewarp", a.prewarp_rad_s, "Tustin pre-warping frequency in rad/s (0: none)")
      ->group(group);
  cmd->add_option("--order", a.order, "Oustaloup order N (1..20): 2N+1 zero/pole pairs per operator")
      ->group(group);
  cmd->add_option("--band", a.band, "Oustaloup band WB,WH in rad/s (WH below Nyquist pi/Ts when deployed)")
      ->group(group);
  cmd->add_option("--rolloff", a.rolloff_rad_s,
                  "derivative roll-off pole wr in rad/s: Kd s s^(mu-1) wr/(s + wr); 0 = min(WH, 1/Ts)")
      ->group(group);
  cmd->add_option("--delay", a.delay_samples, "computation delay in samples (command applied n periods later)")
      ->group(group);
  cmd->add_option("--limits", a.limits, "command saturation UMIN,UMAX in pu")->group(group);
  cmd->add_option("--error-fs", a.error_fs, "Q31: error (pu) represented by 2^31")->group(group);
  cmd->add_option("--command-fs", a.command_fs, "Q31: command (pu) represented by 2^31")
      ->group(group);
  cmd->add_option("--derivative", a.derivative,
                  "what the derivative acts on: error (a set-point step kicks it) or measurement (no kick); "
                  "margins are the same, the set-point response differs")
      ->check(CLI::IsMember({"error", "measurement"}))
      ->group(group);
}

hosted::DeploymentProfile resolve_profile(const ProfileArgs& a) {
  hosted::DeploymentProfile p = a.file.empty() ? hosted::DeploymentProfile{} : hosted::read_profile_file(a.file);
  const auto given = [&a](const char* flag) { return a.cmd != nullptr && a.cmd->count(flag) > 0; };
  if (given("--ts")) p.ts_s = a.ts_s;
  if (given("--realization")) p.realization = a.realization;
  if (given("--method")) p.method = a.method;
  if (given("--prewarp")) p.prewarp_rad_s = a.prewarp_rad_s;
  if (given("--order")) p.order = a.order;
  if (given("--band")) {
    const auto b = parse_number_list(a.band, "--band");
    if (b.size() != 2) throw UsageError(fmt::format("--band needs WB,WH, got {} values", b.size()));
    p.band_wb_rad_s = b[0];
    p.band_wh_rad_s = b[1];
  }
  if (given("--rolloff")) p.rolloff_rad_s = a.rolloff_rad_s;
  if (given("--delay")) p.delay_samples = a.delay_samples;
  if (given("--limits")) {
    const auto l = parse_number_list(a.limits, "--limits");
    if (l.size() != 2) throw UsageError("--limits needs UMIN,UMAX");
    p.limit_min_pu = l[0];
    p.limit_max_pu = l[1];
  }
  if (given("--error-fs")) p.error_full_scale_pu = a.error_fs;
  if (given("--command-fs")) p.command_full_scale_pu = a.command_fs;
  if (given("--derivative")) p.derivative = a.derivative;
  return p;
}

design::ApproxOptions approx_from_profile(const hosted::DeploymentProfile& p, design::Approx method,
                                          bool split_integer) {
  design::validate_band(p.order, p.band_wb_rad_s, p.band_wh_rad_s);
  return {.method = method, .order = p.order, .wb_rad_s = p.band_wb_rad_s, .wh_rad_s = p.band_wh_rad_s,
          .split_integer = split_integer};
}

}  // namespace fopid::cli
