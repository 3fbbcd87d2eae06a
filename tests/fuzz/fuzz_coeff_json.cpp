// Fuzz target: the coefficient-file reader (common/hosted/coeff_file), which every controller
// that loads a file written by `fopid-tune emit` runs first.
// Invariants: nothing crashes, leaks or invokes undefined behaviour; bad input is an InputError
// (CoeffError); an accepted file holds one to 16 designs of the realisation it names, each with
// one to kMaxBranches branches and ordered command limits, and finite positive sample time and
// scales.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/hosted/coeff_file.hpp"
#include "common/hosted/input_error.hpp"
#include "tests/fuzz/fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const fopid::hosted::CoeffFile f = fopid::hosted::parse_coeff_json(text, "fuzz.json");
    const bool f32 = f.realization == "float32";
    FOPID_FUZZ_CHECK(f32 || f.realization == "q31");
    FOPID_FUZZ_CHECK(f32 ? !f.f32.empty() && f.q31.empty() : !f.q31.empty() && f.f32.empty());
    FOPID_FUZZ_CHECK(std::isfinite(f.ts_s) && f.ts_s > 0.0f);
    FOPID_FUZZ_CHECK(std::isfinite(f.error_full_scale) && f.error_full_scale > 0.0f);
    FOPID_FUZZ_CHECK(std::isfinite(f.command_full_scale) && f.command_full_scale > 0.0f);
    // The reader ran the runtime's table check; what the controller relies on must hold.
    const std::size_t n = f32 ? f.f32.size() : f.q31.size();
    FOPID_FUZZ_CHECK(n <= 16);
    for (const auto& d : f.f32) {
      FOPID_FUZZ_CHECK(d.n_branches >= 1 && d.n_branches <= fopid::runtime::kMaxBranches);
      FOPID_FUZZ_CHECK(d.out_min <= d.out_max);
    }
    for (const auto& d : f.q31) {
      FOPID_FUZZ_CHECK(d.n_branches >= 1 && d.n_branches <= fopid::runtime::kMaxBranches);
      FOPID_FUZZ_CHECK(d.out_min <= d.out_max);
    }
  } catch (const fopid::hosted::InputError&) {
  }
  return 0;
}
