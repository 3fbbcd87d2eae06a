// Fuzz target: the plant-file reader (common/hosted/plant_json), shared by fopid-tune --plant and
// the SIL plant simulator.
// Invariants: nothing crashes, leaks or invokes undefined behaviour; bad input is an InputError
// naming a field; an accepted plant passes the model's own parameter check (finite, positive
// time constants, finite gains).
#include <cstddef>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "common/hosted/input_error.hpp"
#include "common/hosted/input_file.hpp"
#include "common/hosted/plant_json.hpp"
#include "common/model/avr_plant.hpp"
#include "tests/fuzz/fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const nlohmann::json j = fopid::hosted::parse_json_input(text, "fuzz.json", "");
    const fopid::model::AvrPlantParams p = fopid::hosted::plant_from_json(j);
    FOPID_FUZZ_CHECK(fopid::model::first_invalid_field(p) == nullptr);
  } catch (const fopid::hosted::InputError& e) {
    FOPID_FUZZ_CHECK(e.what()[0] != '\0');
  }
  return 0;
}
