#pragma once
// Loads the coefficient JSON written by `fopid-tune emit` at run time into runtime tables
// (common/runtime/table.hpp), and validates it exactly as an emitted header is validated at
// compile time (runtime::validate, including the FNV-1a checksum over the stored coefficients).
// Fields read: format_version, realization ("float32" or "q31"), ts_s, full_scale.{error,command},
// checksum ("0x%08x"), designs[].{label, saturation.{out_min,out_max}, saturation_q31 (q31),
// branches[].{kind, stored_gain, sections[].{type, stored}}}. Sections of type "integrator" are
// the runtime's implicit trapezoidal integrator of an integral branch and are not stored.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/runtime/table.hpp"

namespace fopid::board::linux_can {

struct CoeffError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct CoeffFile {
  std::string path;
  std::string name;
  std::string realization;  // "float32" or "q31"
  float ts_s = 0.0f;
  float error_full_scale = 1.0f;
  float command_full_scale = 1.0f;
  std::uint32_t checksum = 0;
  std::vector<std::string> labels;
  std::vector<float> out_min_pu;  // command limits per design, engineering units
  std::vector<float> out_max_pu;
  std::vector<runtime::Design<runtime::Float32>> f32;
  std::vector<runtime::Design<runtime::Q31>> q31;
};

// Throws CoeffError with a message naming the file and the offending JSON field.
CoeffFile load_coeff_file(const std::string& path);
CoeffFile parse_coeff_json(const std::string& text, const std::string& origin);

// The derivative branch of a design alone (for derivative on the measurement), with limits that
// never bind. A design without a derivative branch yields a zero-gain proportional branch.
runtime::Design<runtime::Float32> derivative_only(const runtime::Design<runtime::Float32>& d);
runtime::Design<runtime::Q31> derivative_only(const runtime::Design<runtime::Q31>& d);

// The design without its derivative branch (P and I, same limits): the law of derivative on the
// measurement, whose derivative term is derivative_only() driven by the measurement.
runtime::Design<runtime::Float32> without_derivative(const runtime::Design<runtime::Float32>& d);
runtime::Design<runtime::Q31> without_derivative(const runtime::Design<runtime::Q31>& d);

}  // namespace fopid::board::linux_can
