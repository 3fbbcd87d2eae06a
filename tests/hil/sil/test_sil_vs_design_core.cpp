// The SIL runs over vcan against the in-process simulation that the design core produces:
// `fopid-tune simulate` (host/realize/deployed_sim: the runtime on the same float32 coefficients,
// the plant discretised exactly under ZOH, the delay and the DBC's quantisation through the common
// codec). Independent of the harness's own reference (hil/runner/reference_sim): other plant code
// (design core vs hil/plant), other process. Issue 6: equal within 1e-6.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/hil/support/run_command.hpp"

namespace {

using fopid::hil::test::read_text;
using fopid::hil::test::run_command;

const std::string kSil = FOPID_SIL_DIR;
const std::string kScen = std::string(FOPID_SOURCE_DIR) + "/hil/scenarios";
const std::string kTune = std::string(FOPID_BINARY_DIR) + "/bin/fopid-tune";

struct Columns {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  std::size_t col(const std::string& n) const {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), n) - names.begin());
  }
};

Columns read_csv(const std::string& path) {
  Columns c;
  std::istringstream in(read_text(path));
  std::string line, cell;
  while (std::getline(in, line) && line.rfind('#', 0) == 0) {
  }  // simulate's profile and noise lines
  std::istringstream hs(line);
  while (std::getline(hs, cell, ',')) c.names.push_back(cell);
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::vector<double> row;
    while (std::getline(ls, cell, ',')) {
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      row.push_back(end == cell.c_str() ? std::nan("") : v);  // e.g. ctrl_state "RUN"
    }
    c.rows.push_back(row);
  }
  return c;
}

std::string arg_after(const nlohmann::json& args, const std::string& key, const std::string& fallback) {
  for (std::size_t i = 0; i + 1 < args.size(); ++i) {
    if (args[i] == key) return args[i + 1].get<std::string>();
  }
  return fallback;
}

void compare(const std::string& scenario, const std::string& controller, const std::string& gains) {
  const auto s = nlohmann::json::parse(read_text(kScen + "/" + scenario + ".json"));
  const auto& args = s["controller"]["args"];
  std::string cmd = kTune + " simulate --controller " + controller + " --gains " + gains +
                    " --ts " + std::to_string(s["ts_s"].get<double>()) +
                    " --duration " + std::to_string(s["duration_s"].get<double>()) +
                    " --delay " + std::to_string(s["delay_samples"].get<int>()) +
                    " --initial " + std::to_string(s["setpoint"]["initial"].get<double>()) +
                    " --setpoint-rate " + arg_after(args, "--setpoint-rate", "0.5") +
                    " --limits=" + arg_after(args, "--field-min", "-5") + "," + arg_after(args, "--field-max", "5") +
                    " --field-limits=" + std::to_string(s["plant"]["field_limits_pu"][0].get<double>()) + "," +
                    std::to_string(s["plant"]["field_limits_pu"][1].get<double>());
  for (const auto& p : s["setpoint"]["points"]) {
    cmd += " --step " + std::to_string(p[0].get<double>()) + ":" + std::to_string(p[1].get<double>());
  }
  if (s.contains("noise")) {
    // The same generator and seed as the SIL plant (common/hosted/measurement_noise).
    std::ostringstream noise;
    noise.precision(17);
    noise << " --sensor-noise " << s["noise"]["std_pu"].get<double>() << " --noise-seed " << s["noise"]["seed"].get<std::uint64_t>();
    cmd += noise.str();
  }
  cmd += " --format json";
  const std::string out = kSil + "/design_core_" + scenario + ".csv";
  cmd += " --out " + out;
  const auto r = run_command(cmd, kSil);
  ASSERT_EQ(r.exit_code, 0) << cmd << "\n" << r.err;
  // The figures a run is judged on, predicted and measured, with one convention.
  const auto predicted = nlohmann::json::parse(r.out);
  const auto measured = nlohmann::json::parse(read_text(kSil + "/runs/" + scenario + "/metrics.json"));
  EXPECT_NEAR(predicted["command"]["rms_about_mean_pu"].get<double>(),
              measured["command"]["rms_about_mean_pu"].get<double>(), 1e-6) << scenario;
  EXPECT_NEAR(predicted["command"]["at_limits_s"].get<double>(), measured["command"]["at_limits_s"].get<double>(), 1e-9)
      << scenario;
  EXPECT_NEAR(predicted["step"]["ss_error_pu"].get<double>(), measured["step"]["ss_error_pu"].get<double>(), 1e-6)
      << scenario;

  const Columns ref = read_csv(out);
  const Columns vcan = read_csv(kSil + "/runs/" + scenario + "/trace.csv");
  ASSERT_EQ(ref.rows.size(), vcan.rows.size());
  const std::size_t rv = ref.col("terminal_voltage_pu"), rc = ref.col("field_cmd_pu");
  const std::size_t vv = vcan.col("terminal_voltage_pu"), vc = vcan.col("field_cmd_pu");
  ASSERT_LT(vv, vcan.names.size());
  ASSERT_LT(vc, vcan.names.size());
  double worst_v = 0.0, worst_cmd = 0.0, peak_v = 0.0;
  for (std::size_t k = 0; k < ref.rows.size(); ++k) {
    worst_v = std::max(worst_v, std::abs(ref.rows[k][rv] - vcan.rows[k][vv]));
    worst_cmd = std::max(worst_cmd, std::abs(ref.rows[k][rc] - vcan.rows[k][vc]));
    peak_v = std::max(peak_v, vcan.rows[k][vv]);
  }
  testing::Test::RecordProperty("max_abs_terminal_voltage_difference_pu", std::to_string(worst_v));
  testing::Test::RecordProperty("max_abs_field_command_difference_pu", std::to_string(worst_cmd));
  EXPECT_LE(worst_v, 1e-6) << scenario << ": terminal voltage over vcan vs fopid-tune simulate";
  EXPECT_LE(worst_cmd, 1e-6) << scenario << ": field command over vcan vs fopid-tune simulate";
  EXPECT_GT(peak_v, 0.3) << "a real step response, not two flat lines";
}

// Pan & Das (2013), Table 1, as in tests/hil/support/emit_paper_coeffs.cpp.
TEST(SilVsDesignCore, B1StepEqualsFopidTuneSimulate) {
  compare("b1_step", "fopid", "0.963224,0.359946,0.281638,0.549116,1.830795");
}
TEST(SilVsDesignCore, B2StepEqualsFopidTuneSimulate) {
  compare("b2_step", "pid", "0.077937,0.026848,0.40557");
}
// With sensor noise: the prediction draws the SIL plant's noise sequence, so it still agrees.
TEST(SilVsDesignCore, B2StepWithSensorNoiseEqualsFopidTuneSimulate) {
  compare("b2_step_noise", "pid", "0.077937,0.026848,0.40557");
}

}  // namespace
