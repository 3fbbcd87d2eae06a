#pragma once
// In-process reference of a lockstep scenario: the plant loop of a SIL run (the same plant
// simulator, noise, fault injector and frames) against the firmware's application itself
// (hil/runner/device_under_test.hpp), configured from the scenario's typed controller arguments
// through the application's own rule (fw::make_app_config) and running the coefficient file's
// laws in their realisation (float32 or Q31). No CAN, no processes: what an over-vcan run must
// reproduce, and it cannot drift from the firmware because it is the firmware.
//
// Not covered: realtime scenarios (wall-clock timing) and the `silent` fault, which a lockstep
// controller only notices through its wall-clock idle steps.
#include <string>
#include <vector>

#include "common/hosted/coeff_file.hpp"
#include "hil/runner/plant_loop.hpp"
#include "hil/runner/scenario.hpp"

namespace fopid::hil {

// Returns false with a message for what the reference cannot simulate.
bool reference_simulation(const Scenario& s, const hosted::CoeffFile& coeffs, std::vector<TraceRow>& out, std::string& error);

// The whole result (trace, frames, the controller as the plant saw it), for callers that need
// more than the trace; `ok` false with `error` set for what the reference cannot simulate.
PlantRunResult reference_run(const Scenario& s, const hosted::CoeffFile& coeffs);

}  // namespace fopid::hil
