#pragma once
// The writer of the coefficient JSON that coeff_file.hpp reads: the two sit side by side so that
// the format has one definition. It writes the fields the reader checks (format_version,
// realization, ts_s, full_scale, checksum, designs[].{label, saturation, saturation_q31,
// branches[].{kind, stored_gain, sections[].{type, stored}}}); whatever a program adds beside
// them (emit's design, margins, effective num/den) the reader ignores. An integral branch gets
// its implicit trapezoidal integrator as a last section of type "integrator", as the runtime
// realises it.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/runtime/table.hpp"

namespace fopid::hosted {

template <class R>
struct CoeffDesign {
  std::string label;
  // Command limits in engineering units as the designer gave them (the stored limits of a Q31
  // design are its Q31 counts; a float32 design stores them rounded).
  double out_min_pu = -1.0;
  double out_max_pu = 1.0;
  runtime::Design<R> stored{};
};

// R: runtime::Float32, runtime::Q31 or runtime::Float64.
template <class R>
struct CoeffTable {
  std::string name;
  double ts_s = 0.0;
  double error_full_scale = 1.0;
  double command_full_scale = 1.0;
  std::vector<CoeffDesign<R>> designs;
};

// runtime::content_checksum of the table the file describes (what runtime::validate checks).
template <class R>
std::uint32_t coeff_checksum(const CoeffTable<R>& table);

template <class R>
nlohmann::json coeff_json(const CoeffTable<R>& table);

// "float32", "q31" or "float64": the file's name of a realisation.
template <class R>
const char* realization_name();

}  // namespace fopid::hosted
