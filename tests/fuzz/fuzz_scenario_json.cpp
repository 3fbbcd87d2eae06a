// Fuzz target: the SIL scenario reader (hil/runner/scenario), which turns a file into typed specs
// (plant, faults, assertions, controller arguments) before anything runs.
// Invariants: nothing crashes, hangs, leaks or invokes undefined behaviour; a refused scenario
// comes with a message; an accepted one has a finite positive sample time and duration, a
// bounded number of periods, and a valid plant.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "common/model/avr_plant.hpp"
#include "hil/runner/scenario.hpp"
#include "tests/fuzz/fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const nlohmann::json j = nlohmann::json::parse(data, data + size, nullptr, false);
  if (j.is_discarded()) return 0;
  fopid::hil::Scenario s;
  std::string error;
  // A folder that holds no plant file: a "plant.file" key is read and refused, never a hang.
  if (!fopid::hil::parse_scenario(j, "/nonexistent-fopid-fuzz", s, error)) {
    FOPID_FUZZ_CHECK(!error.empty());
    return 0;
  }
  FOPID_FUZZ_CHECK(std::isfinite(s.ts_s) && s.ts_s > 0.0);
  FOPID_FUZZ_CHECK(std::isfinite(s.duration_s) && s.duration_s > 0.0);
  FOPID_FUZZ_CHECK(s.periods() > 0);
  FOPID_FUZZ_CHECK(fopid::model::first_invalid_field(s.plant) == nullptr);
  return 0;
}
