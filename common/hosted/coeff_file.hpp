#pragma once
// The coefficient JSON written by `fopid-tune emit` (host/realize/emit.cpp writes it through
// branch_kind_name below), read into runtime tables (common/runtime/table.hpp) and validated
// exactly as an emitted header is validated at compile time (runtime::validate, including the
// FNV-1a checksum over the stored coefficients). Every reader of the format uses this one.
// Fields read: format_version, realization ("float32" or "q31"), ts_s, full_scale.{error,command},
// checksum ("0x%08x"), designs[].{label, saturation.{out_min,out_max}, saturation_q31 (q31),
// branches[].{kind, stored_gain, sections[].{type, stored}}}. Sections of type "integrator" are
// the runtime's implicit trapezoidal integrator of an integral branch and are not stored.
#include <cstdint>
#include <string>
#include <vector>

#include "common/hosted/input_error.hpp"
#include "common/runtime/table.hpp"

namespace fopid::hosted {

// field(): the dotted JSON path of the offending value ("designs[0].branches[1].kind").
struct CoeffError : InputError {
  using InputError::InputError;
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

// The names of BranchKind in the file ("proportional", "integral", "derivative").
const char* branch_kind_name(runtime::BranchKind kind);

}  // namespace fopid::hosted
