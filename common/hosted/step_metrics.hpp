#pragma once
// Step-response metrics of a sampled response, with one convention for every caller: the design
// core's continuous step (host/design/step_response), the deployed sampled loop
// (host/realize/evaluate_discrete) and SIL traces (hil/runner/run_report).
//
// The step is the one at step_time_s, from y0 (the output before the step) to `target` (the level
// the output must reach), evaluated on the samples with step_time_s <= t <= end_s. With
// span = target - y0 and dir its sign:
//   overshoot_pct    100 * max(0, dir (peak - target)) / |span|, peak taken in the step's direction
//   peak_time_s      time of the peak after the step (a sample instant)
//   rise_time_s      first reach of y0 + 0.9 span minus first reach of y0 + 0.1 span, each linearly
//                    interpolated between the samples around it
//   settling_time_s  time after the step of the last entry into target +- 2 % |span|, interpolated
//                    to the crossing; 0 when the output never leaves the band
//   iae              integral of |r - y| dt, trapezoidal rule on the samples (any spacing)
//   itse             integral of (t - step_time_s) (r - y)^2 dt, same rule
//   final_value      the caller's exact value when it has one (a model's DC output), otherwise the
//                    mean of y over the last 10 % of the window's samples
//   steady_state_error  r at the end of the window minus final_value
// A metric the window does not determine (the output never reaches 10 % or 90 % of the span, or
// is outside the band at the end) is NaN: no sentinel can be mistaken for a time.
#include <limits>
#include <vector>

namespace fopid::hosted {

struct StepWindow {
  static constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();
  double step_time_s = 0.0;
  double end_s = std::numeric_limits<double>::infinity();
  double y0 = kUnset;           // unset: the last sample before the step, else the first sample
  double target = kUnset;       // unset: the reference at the step
  double final_value = kUnset;  // unset: the mean of the last 10 % of the window
};

struct StepMetrics {
  double step_time_s = 0.0;
  double y0 = 0.0;
  double target = 0.0;
  double overshoot_pct = 0.0;
  double peak_value = 0.0;
  double peak_time_s = 0.0;
  double rise_time_s = StepWindow::kUnset;
  double settling_time_s = StepWindow::kUnset;
  double iae = 0.0;
  double itse = 0.0;
  double final_value = StepWindow::kUnset;
  double steady_state_error = StepWindow::kUnset;
  double horizon_s = 0.0;  // length of the window: last sample minus step time
};

// t_s ascending; reference and y sampled at t_s. An empty window gives the defaults.
StepMetrics step_metrics(const std::vector<double>& t_s, const std::vector<double>& reference,
                         const std::vector<double>& y, const StepWindow& window);

}  // namespace fopid::hosted
