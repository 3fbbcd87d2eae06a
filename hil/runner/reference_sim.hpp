#pragma once
// In-process reference of a fault-free lockstep scenario: the same plant simulator, the common
// runtime controller on the same float32 coefficients, the DBC's quantisation of measurement
// (2^-22 pu) and field command (0.001 pu, signed) through the common codec, the controller
// application's set-point rate limiter, command clamp and bumpless start, and the same command
// delay. No CAN, no processes: what an over-vcan run must reproduce.
//
// Supported controller options (read from the scenario's controller args, as fopid-ctrl reads
// them): --setpoint-rate, --field-min, --field-max, --design, --derivative error|measurement.
#include <string>
#include <vector>

#include "hil/runner/coeff_json.hpp"
#include "hil/runner/plant_loop.hpp"
#include "hil/runner/scenario.hpp"

namespace fopid::hil {

// Returns false with a message for what the reference cannot simulate (faults, Q31, options).
bool reference_simulation(const Scenario& s, const CoeffFile& coeffs, std::vector<TraceRow>& out, std::string& error);

}  // namespace fopid::hil
