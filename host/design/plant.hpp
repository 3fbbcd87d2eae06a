#pragma once
// The AVR plant on the host: frequency responses and a state-space model. Parameters and their
// validity rule live in common/model/avr_plant.hpp, the plant file in common/hosted/plant_json.hpp.
#include <Eigen/Dense>
#include <complex>

#include "common/hosted/plant_json.hpp"
#include "common/model/avr_plant.hpp"

namespace fopid::design {

using model::AvrPlantParams;
using model::FirstOrderBlock;

// Throws InputError naming the first invalid field (e.g. "exciter.tau_s").
void validate(const AvrPlantParams& plant);

using hosted::load_plant;
using hosted::plant_from_json;
using hosted::plant_to_json;
using hosted::plant_to_text;

std::complex<double> block_at(const FirstOrderBlock& b, std::complex<double> s);
std::complex<double> block_response(const FirstOrderBlock& b, double w_rad_s);

// The forward path A E G (controller output to terminal voltage) and the sensor S at s = j w.
struct PlantResponse {
  std::complex<double> forward;
  std::complex<double> sensor;
};
PlantResponse plant_response(const AvrPlantParams& plant, double w_rad_s);
PlantResponse plant_at(const AvrPlantParams& plant, std::complex<double> s);

// x' = a x + b u; states are the block outputs in loop order: amplifier, exciter, generator,
// sensor. Output rows: terminal voltage (generator output) and measured voltage (sensor output).
struct PlantStateSpace {
  Eigen::Matrix4d a;
  Eigen::Vector4d b;
  Eigen::RowVector4d c_terminal;
  Eigen::RowVector4d c_sensor;
};
PlantStateSpace plant_state_space(const AvrPlantParams& plant);

}  // namespace fopid::design
