#pragma once
// Coefficient header and JSON writer for `fopid-tune emit`.
//
// NAME.h: `#pragma once`, one constexpr fopid::runtime::Table in `namespace NAME` (several designs,
// selectable at run time by index: NAME::table.designs[i], labels in NAME::kLabels), checked by a
// static_assert of fopid::runtime::validate(); no dynamic initialisation. It includes only
// common/runtime/table.hpp (the format it instantiates), so it compiles on its own with the
// repository root on the include path, for the host and for arm-none-eabi.
// NAME.json: the same content, plus the design, margins, accuracy figures, the effective z-domain
// num/den of every section (float64 values of exactly the stored coefficients) and the checksum.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "host/realize/discretize.hpp"
#include "host/realize/quantize.hpp"

namespace fopid::realize {

struct EmitItem {
  std::string label;            // e.g. "B1", "knee", "row 3"
  nlohmann::json design;        // gains, orders, band, convention, method (caller's description)
  nlohmann::json margins;       // {"ideal": ..., "sampled": ...}
  nlohmann::json accuracy;      // realised vs float64 discrete vs continuous
  nlohmann::json noise_gain;    // the realised controller's measurement-noise gain
  QuantizedDesign quantized;    // what is stored
};

struct EmitOptions {
  std::string name;             // C++ identifier: namespace of the header, file stem
  Realization realization = Realization::float32;
  std::string tool_version;
  nlohmann::json profile;       // the deployment profile the designs were realised under
  std::vector<std::string> warnings;  // written into the header (comments and kWarning) and the JSON
};

// True when `name` is a valid C++ identifier that is not a keyword of C++20.
bool is_valid_identifier(const std::string& name);
// Throws hosted::InputError with field "name" unless is_valid_identifier(name).
void validate_name(const std::string& name);

std::uint32_t table_checksum(const EmitOptions& opt, const std::vector<EmitItem>& items);
std::string header_text(const EmitOptions& opt, const std::vector<EmitItem>& items);
nlohmann::json json_document(const EmitOptions& opt, const std::vector<EmitItem>& items);

}  // namespace fopid::realize
