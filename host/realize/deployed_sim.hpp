#pragma once
// Time-domain simulation of the loop as deployed, in one process: the common runtime controller on
// the stored coefficients of a realisation, the design core's AVR plant discretised exactly with a
// zero-order hold (matrix exponential of the augmented system, so the result does not depend on a
// step size), the computation delay, the command limits and, optionally, the CAN signal
// quantisation of the DBC (measurement and field command are passed through the common codec's
// encode/decode, exactly what travels over the bus). This is the reference a SIL run over vcan
// must reproduce (`fopid-tune simulate`).
//
// Timing convention, per control period k (t = k Ts):
//   measured  = sensor output at t (quantised)
//   setpoint  = profile(t), rate-limited by setpoint_rate_pu_s (float32 arithmetic, like the
//               controller application), quantised like the measurement
//   command   = clamp(controller.step(setpoint - measured)), quantised
//   applied   = command of period k - delay_samples (0 before the first one), clamped to the field
//               limits, held over [t, t + Ts).
// The controller starts bumplessly from command 0 with zero error (the plant at rest).
#include <cstdint>
#include <string>
#include <vector>

#include "host/design/plant.hpp"
#include "host/realize/quantize.hpp"

namespace fopid::realize {

struct SetpointStep {
  double at_s = 0.1;
  double to_pu = 1.0;
};

struct DeployedSimOptions {
  double duration_s = 3.0;
  double initial_setpoint_pu = 0.0;
  std::vector<SetpointStep> steps{{0.1, 1.0}};
  double setpoint_rate_pu_s = 0.0;  // <= 0: no rate limit
  int delay_samples = 1;
  bool dbc_quantisation = true;
  double field_min_pu = -5.0;  // the exciter's field-voltage limits (plant side)
  double field_max_pu = 5.0;
};

struct DeployedSample {
  double t_s;
  double setpoint_pu;
  double terminal_voltage_pu;
  double measured_pu;
  double field_cmd_pu;
  double applied_field_pu;
};

// Throws design::InputError for options it cannot simulate (duration <= 0, negative delay, ...).
std::vector<DeployedSample> simulate_deployed(const QuantizedDesign& design, const design::AvrPlantParams& plant,
                                              const DeployedSimOptions& options);

}  // namespace fopid::realize
