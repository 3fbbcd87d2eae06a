#pragma once
// How busy a field command is, one convention for `fopid-tune simulate` and the SIL runs:
//   rms_about_mean_pu: sqrt(mean((u - mean(u))^2)) over the last `tail_fraction` of the samples,
//     where the step response has settled and what is left is the answer to sensor noise and
//     quantisation (a limit cycle shows here too);
//   at_limits_s: ts_s times the number of samples with u <= lo or u >= hi over the whole run.
// NaN for an empty trace.
#include <vector>

namespace fopid::hosted {

struct CommandActivity {
  double rms_about_mean_pu;
  double at_limits_s;
};

CommandActivity command_activity(const std::vector<double>& u_pu, double ts_s, double lo_pu, double hi_pu,
                                 double tail_fraction = 0.2);

}  // namespace fopid::hosted
