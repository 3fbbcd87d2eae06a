#pragma once
// The AVR plant as a state-space model, stepped exactly (zero-order hold) at a sub-step of the
// controller period.
//
// States are the outputs of the four first-order blocks K / (1 + tau s):
//   x0 amplifier output, x1 exciter output (field voltage), x2 generator output, x3 sensor output.
// Inputs (held constant over a sub-step):
//   u0 field command (after the field limits), u1 load disturbance at the generator terminals.
// The terminal voltage is x2 + u1 (a load step appears as a step at the generator output, as in
// the usual linear AVR disturbance studies); the sensor filters the terminal voltage.
//
// The loop-gain multiplier scales the exciter gain K_E (the paper raises "the exciter gain" by
// 3, 5, 8, 12 and 17). Field limits clamp the command entering the amplifier, which keeps the
// discretisation exact (the clamped input is still constant over the sub-step).
#include <Eigen/Dense>

#include "common/hosted/zoh.hpp"
#include "common/model/avr_plant.hpp"

namespace fopid::hil {

struct FieldLimits {
  double min_pu = -1e9;
  double max_pu = 1e9;
};

class AvrPlantSim {
 public:
  // `params` must be valid (model::first_invalid_field returns nullptr); substep_s > 0.
  AvrPlantSim(const model::AvrPlantParams& params, double loop_gain_multiplier, double substep_s,
              FieldLimits limits);

  // Replaces the parameters (a time-constant change during a scenario); the block outputs
  // carry over, which is what a physical parameter change does to them.
  void set_params(const model::AvrPlantParams& params, double loop_gain_multiplier);

  // Advances one sub-step with the field command and load disturbance held over it.
  void step(double field_cmd_pu, double load_pu);

  double terminal_voltage_pu() const { return x_(2) + load_pu_; }
  double sensor_output_pu() const { return x_(3); }
  double field_voltage_pu() const { return x_(1); }
  double applied_field_cmd_pu() const { return applied_cmd_pu_; }
  const Eigen::Vector4d& state() const { return x_; }
  double substep_s() const { return h_s_; }

  // The continuous model with the multiplier applied (used for the exact discretisation and by
  // tests that compare against analytic responses).
  static void continuous_model(const model::AvrPlantParams& params, double loop_gain_multiplier,
                               Eigen::Matrix4d& a, Eigen::Matrix<double, 4, 2>& b);

 private:
  double h_s_;
  FieldLimits limits_;
  Eigen::Matrix4d phi_;
  Eigen::Matrix<double, 4, 2> gamma_;
  Eigen::Vector4d x_ = Eigen::Vector4d::Zero();
  double load_pu_ = 0.0;
  double applied_cmd_pu_ = 0.0;
};

}  // namespace fopid::hil
