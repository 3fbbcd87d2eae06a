#include "hil/plant/avr_plant_sim.hpp"

#include <algorithm>

namespace fopid::hil {

void AvrPlantSim::continuous_model(const model::AvrPlantParams& p, double loop_gain_multiplier,
                                   Eigen::Matrix4d& a, Eigen::Matrix<double, 4, 2>& b) {
  const double ka = p.amplifier.gain, ta = p.amplifier.tau_s;
  const double ke = p.exciter.gain * loop_gain_multiplier, te = p.exciter.tau_s;
  const double kg = p.generator.gain, tg = p.generator.tau_s;
  const double ks = p.sensor.gain, ts = p.sensor.tau_s;
  a.setZero();
  b.setZero();
  a(0, 0) = -1.0 / ta;
  b(0, 0) = ka / ta;
  a(1, 1) = -1.0 / te;
  a(1, 0) = ke / te;
  a(2, 2) = -1.0 / tg;
  a(2, 1) = kg / tg;
  a(3, 3) = -1.0 / ts;
  a(3, 2) = ks / ts;
  b(3, 1) = ks / ts;
}

AvrPlantSim::AvrPlantSim(const model::AvrPlantParams& params, double loop_gain_multiplier, double substep_s,
                         FieldLimits limits)
    : h_s_(substep_s), limits_(limits) {
  set_params(params, loop_gain_multiplier);
}

void AvrPlantSim::set_params(const model::AvrPlantParams& params, double loop_gain_multiplier) {
  Eigen::Matrix4d a;
  Eigen::Matrix<double, 4, 2> b;
  continuous_model(params, loop_gain_multiplier, a, b);
  const hosted::ZohModel d = hosted::zoh_discretise(a, b, h_s_);
  phi_ = d.phi;
  gamma_ = d.gamma;
}

void AvrPlantSim::step(double field_cmd_pu, double load_pu) {
  applied_cmd_pu_ = std::clamp(field_cmd_pu, limits_.min_pu, limits_.max_pu);
  load_pu_ = load_pu;
  const Eigen::Vector2d u(applied_cmd_pu_, load_pu);
  x_ = phi_ * x_ + gamma_ * u;
}

}  // namespace fopid::hil
