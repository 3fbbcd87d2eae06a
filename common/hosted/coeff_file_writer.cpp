#include "common/hosted/coeff_file_writer.hpp"

#include <fmt/format.h>

#include <type_traits>

#include "common/hosted/coeff_file.hpp"

namespace fopid::hosted {

namespace rt = fopid::runtime;
using nlohmann::json;

namespace {

json gain_json(float g) { return g; }
json gain_json(double g) { return g; }
json gain_json(const rt::Q31::Gain& g) { return {{"q", g.q}, {"exp", g.exp}}; }

json section_json(const rt::Float32::Section& s) { return {{"dp", s.dp}, {"c", s.c}}; }
json section_json(const rt::Float64::Section& s) { return {{"dp", s.dp}, {"c", s.c}}; }
json section_json(const rt::Q31::Section& s) {
  return {{"dp_q", s.dp_q}, {"dp_sh", s.dp_sh}, {"c_q", s.c_q}, {"c_exp", s.c_exp}};
}

template <class R>
json branch_json(const rt::Branch<R>& b) {
  json sections = json::array();
  for (std::uint32_t s = 0; s < b.n_sections; ++s) {
    sections.push_back({{"type", "delta"}, {"stored", section_json(b.sections[s])}});
  }
  if (b.kind == rt::BranchKind::integral) {
    sections.push_back({{"type", "integrator"}, {"stored", "trapezoidal integrator, gain folded into the branch gain"}});
  }
  return {{"kind", branch_kind_name(b.kind)}, {"stored_gain", gain_json(b.gain)}, {"sections", sections}};
}

}  // namespace

template <class R>
const char* realization_name() {
  if constexpr (std::is_same_v<R, rt::Q31>) {
    return "q31";
  } else if constexpr (std::is_same_v<R, rt::Float64>) {
    return "float64";
  } else {
    return "float32";
  }
}

template <class R>
std::uint32_t coeff_checksum(const CoeffTable<R>& t) {
  std::vector<rt::Design<R>> stored;
  for (const auto& d : t.designs) stored.push_back(d.stored);
  return rt::content_checksum<R>(rt::kFormatVersion, R::id, static_cast<float>(t.ts_s),
                                 static_cast<float>(t.error_full_scale), static_cast<float>(t.command_full_scale),
                                 static_cast<std::uint32_t>(stored.size()), stored.data(), stored.size());
}

template <class R>
json coeff_json(const CoeffTable<R>& t) {
  json doc;
  doc["name"] = t.name;
  doc["format_version"] = rt::kFormatVersion;
  doc["ts_s"] = t.ts_s;
  doc["realization"] = realization_name<R>();
  doc["full_scale"] = {{"error", t.error_full_scale}, {"command", t.command_full_scale}};
  doc["checksum"] = fmt::format("0x{:08x}", coeff_checksum(t));
  doc["checksum_algorithm"] = "FNV-1a 32 over the table's canonical 32-bit word stream (common/runtime/table.hpp)";
  json designs = json::array();
  for (const auto& d : t.designs) {
    json jd;
    jd["label"] = d.label;
    jd["saturation"] = {{"out_min", d.out_min_pu}, {"out_max", d.out_max_pu}};
    if constexpr (std::is_same_v<R, rt::Q31>) {
      jd["saturation_q31"] = {{"out_min", d.stored.out_min}, {"out_max", d.stored.out_max}};
    }
    json branches = json::array();
    for (std::uint32_t b = 0; b < d.stored.n_branches; ++b) branches.push_back(branch_json(d.stored.branches[b]));
    jd["branches"] = branches;
    designs.push_back(jd);
  }
  doc["designs"] = designs;
  return doc;
}

#define FOPID_COEFF_WRITER(R)                                    \
  template const char* realization_name<R>();                    \
  template std::uint32_t coeff_checksum<R>(const CoeffTable<R>&); \
  template json coeff_json<R>(const CoeffTable<R>&);
FOPID_COEFF_WRITER(rt::Float32)
FOPID_COEFF_WRITER(rt::Q31)
FOPID_COEFF_WRITER(rt::Float64)
#undef FOPID_COEFF_WRITER

}  // namespace fopid::hosted
