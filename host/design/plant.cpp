#include "host/design/plant.hpp"

#include <fmt/format.h>

#include "host/design/input_error.hpp"

namespace fopid::design {

using cd = std::complex<double>;

void validate(const AvrPlantParams& plant) {
  if (const char* bad = model::first_invalid_field(plant)) {
    throw InputError(bad, fmt::format("plant field {} must be finite and > 0", bad));
  }
}

cd block_at(const FirstOrderBlock& b, cd s) { return b.gain / (1.0 + b.tau_s * s); }

cd block_response(const FirstOrderBlock& b, double w_rad_s) {
  // K / (1 + j w tau) = K (1 - j w tau) / (1 + (w tau)^2), without a library complex division
  const double wt = w_rad_s * b.tau_s;
  const double k = b.gain / (1.0 + wt * wt);
  return {k, -k * wt};
}

PlantResponse plant_response(const AvrPlantParams& p, double w_rad_s) {
  const cd fwd = block_response(p.amplifier, w_rad_s) * block_response(p.exciter, w_rad_s) *
                 block_response(p.generator, w_rad_s);
  return {fwd, block_response(p.sensor, w_rad_s)};
}

PlantResponse plant_at(const AvrPlantParams& p, cd s) {
  return {block_at(p.amplifier, s) * block_at(p.exciter, s) * block_at(p.generator, s),
          block_at(p.sensor, s)};
}

PlantStateSpace plant_state_space(const AvrPlantParams& p) {
  PlantStateSpace ss;
  ss.a.setZero();
  ss.b.setZero();
  const FirstOrderBlock* blocks[4] = {&p.amplifier, &p.exciter, &p.generator, &p.sensor};
  for (int i = 0; i < 4; ++i) {
    const double inv_tau = 1.0 / blocks[i]->tau_s;
    ss.a(i, i) = -inv_tau;
    if (i > 0) ss.a(i, i - 1) = blocks[i]->gain * inv_tau;
  }
  ss.b(0) = p.amplifier.gain / p.amplifier.tau_s;
  ss.c_terminal << 0.0, 0.0, 1.0, 0.0;
  ss.c_sensor << 0.0, 0.0, 0.0, 1.0;
  return ss;
}

}  // namespace fopid::design
