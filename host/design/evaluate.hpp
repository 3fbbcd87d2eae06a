#pragma once
// One evaluation of a FOPID/PID design on the AVR plant: margins of the chosen loop, Ms of L S,
// closed-loop stability, optionally step metrics. Pure and thread-safe (no shared state), and
// cheap enough for the NSGA-II tuner's tens of thousands of calls per run.
//
// Stability method: rational controllers (Oustaloup/refined, or the exact PID) use the balanced
// eigenvalues of the closed-loop state-space model (closed_loop.hpp); exact fractional controllers
// use the argument principle on 1 + L S (argument_principle.hpp), which counts right-half-plane
// closed-loop roots but has no pole to report (slowest_pole is NaN then).
#include <optional>
#include <string>
#include <vector>

#include "host/design/controller.hpp"
#include "host/design/loop_analysis.hpp"
#include "host/design/plant.hpp"
#include "host/design/step_response.hpp"

namespace fopid::design {

// effective: the paper's G_eff = L / (1 + L (S - 1)) (unity feedback, same closed loop);
// sensor: the loop broken at the sensor, L S.   L = C A E G.
enum class LoopKind { effective, sensor };
const char* to_string(LoopKind loop);
LoopKind loop_from_string(const std::string& name);  // throws InputError

// automatic: eigenvalues for rational controllers, argument principle otherwise.
// argument_principle: also for rational ones; a few microseconds instead of an eigenvalue
// problem of 4 + 2(2N+1) states, but no slowest pole (NaN). eigenvalues: rational only.
enum class StabilityMethod { automatic, eigenvalues, argument_principle };

struct EvalOptions {
  ApproxOptions approx;
  LoopKind loop = LoopKind::effective;
  LogGrid grid;
  bool stability = true;
  StabilityMethod stability_method = StabilityMethod::automatic;
  bool step = false;
  StepOptions step_options;
};

struct EvalReport {
  double wgc_rad_s;  // J1: highest-frequency gain crossover of the chosen loop
  double pm_deg;     // J2: phase margin there
  double wpc_rad_s;
  double gm_db;
  double min_pm_deg;
  double ms;          // max |1 / (1 + L S)|
  double ms_w_rad_s;
  bool stability_checked;
  bool closed_loop_stable;
  int rhp_pole_count;
  double slowest_pole_re;  // largest real part of the closed-loop poles (NaN if not rational)
  double slowest_pole_im;
  std::string stability_method;  // "eigenvalues" or "argument-principle"
  std::vector<GainCrossover> gain_crossovers;
  std::vector<PhaseCrossover> phase_crossovers;
  std::optional<StepMetrics> step;  // set when requested and the (stand-in) model is stable
  // The model the step was computed on when it is not the evaluated loop's own: for exact
  // fractional operators, the Oustaloup approximation of the same order and band.
  std::string step_model = {};
  // Why the loop could not be evaluated in double precision (a response that overflows, as gains
  // near 1e308 give); empty when every intermediate was finite. A report with a reason has NaN
  // margins and an unstable verdict, so an optimiser treats it as an infeasible candidate.
  std::string not_evaluable = {};
};

// The report of margins and sensitivity alone (stability not checked, no step), which the
// evaluations complete.
EvalReport margins_report(const LoopMargins& margins, const SensitivityPeak& sensitivity);

// The report of a loop that cannot be evaluated: NaN margins, unstable, `reason` in not_evaluable.
EvalReport not_evaluable_report(std::string reason);

EvalReport evaluate(const FopidGains& gains, const AvrPlantParams& plant, const EvalOptions& options);
EvalReport evaluate(const ControllerModel& controller, const AvrPlantParams& plant,
                    const EvalOptions& options);

// The loop frequency responses, for callers that need them directly (plots, tests).
std::complex<double> loop_response(const ControllerModel& c, const AvrPlantParams& plant,
                                   LoopKind loop, double w_rad_s);

}  // namespace fopid::design
