#pragma once
// Builds coefficient JSON documents in the layout `fopid-tune emit` writes, with the checksum
// computed through the runtime's content_checksum on an independently filled table.
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <string>

#include "common/runtime/table.hpp"
#include "tests/common/runtime/design_builder.hpp"

namespace fopid::hosted::test {

struct PidFixture {
  float kp = 0.5f;
  float gi = 0.01f;   // integrator increment gain (Ki Ts / 2 folded)
  float kd = 0.2f;
  float d_dp = 0.5f;  // derivative section: roll-off pole 1 - dp, zero at z = 1 (c = -1)
  float out_min = -5.0f;
  float out_max = 5.0f;
  float ts_s = 0.001f;
};

inline std::uint32_t fixture_checksum(const PidFixture& p) {
  namespace rt = fopid::runtime;
  auto t = rt::test::table_of<rt::Float32, 1>(p.ts_s, 1.0f, 1.0f);
  t.designs[0] = rt::test::DesignBuilder<rt::Float32>(p.out_min, p.out_max).p(p.kp).i(p.gi).d(p.kd, {{p.d_dp, -1.0f}}).design;
  return rt::content_checksum(t);
}

inline nlohmann::json fixture_json(const PidFixture& p) {
  using nlohmann::json;
  char sum[16];
  std::snprintf(sum, sizeof sum, "0x%08x", fixture_checksum(p));
  json doc;
  doc["tool"] = "fopid-tune";
  doc["name"] = "fixture_pid";
  doc["format_version"] = fopid::runtime::kFormatVersion;
  doc["ts_s"] = p.ts_s;
  doc["realization"] = "float32";
  doc["full_scale"] = {{"error", 1.0}, {"command", 1.0}};
  doc["checksum"] = sum;
  json d;
  d["index"] = 0;
  d["label"] = "fixture";
  d["saturation"] = {{"out_min", p.out_min}, {"out_max", p.out_max}};
  d["branches"] = json::array(
      {json{{"name", "P"}, {"kind", "proportional"}, {"gain", p.kp}, {"stored_gain", p.kp}, {"sections", json::array()}},
       json{{"name", "I"}, {"kind", "integral"}, {"gain", p.gi}, {"stored_gain", p.gi},
            {"sections", json::array({json{{"type", "integrator"}, {"stored", "trapezoidal integrator"}}})}},
       json{{"name", "D"}, {"kind", "derivative"}, {"gain", p.kd}, {"stored_gain", p.kd},
            {"sections", json::array({json{{"type", "delta"}, {"stored", {{"dp", p.d_dp}, {"c", -1.0}}}}})}}});
  doc["designs"] = json::array({d});
  return doc;
}

// One file per test process: CTest runs the discovered tests in parallel processes.
inline std::string write_fixture(const nlohmann::json& doc, const std::string& name) {
  const std::string path = std::string(FOPID_BINARY_DIR) + "/" + std::to_string(::getpid()) + "_" + name;
  std::ofstream(path) << doc.dump(2);
  return path;
}

}  // namespace fopid::hosted::test
