// metrics.json as fopid-hil-plant writes it and fopid-hil-run / fopid-hil-study read it: what is
// read back is what was put in (values chosen here, not computed by the code), an undetermined
// metric survives as NaN, and a damaged file is refused with the field that is wrong.
#include "hil/runner/metrics_file.hpp"
#include "tests/common/hosted/scratch_dir.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <unistd.h>

#include <vector>

namespace {

namespace fs = std::filesystem;
using fopid::hil::MetricsRecord;

fs::path scratch() { return fopid::test::process_scratch("fopid_metrics_file"); }

std::string write(const std::string& name, const std::string& text) {
  const fs::path p = scratch() / name;
  std::ofstream(p) << text;
  return p.string();
}

nlohmann::json sample() {
  fopid::hil::Scenario s;
  s.name = "sample";
  fopid::hil::PlantRunResult r;
  r.injected.dropped = 3;
  r.ctrl.replies_missing = 2;
  r.kernel_drops = 1;
  r.ctrl.cmd_min_pu = -0.25;
  r.ctrl.cmd_max_pu = 4.5;
  fopid::hil::ScenarioMetrics m;
  m.has_step = true;
  m.step.overshoot_pct = 12.5;
  m.step.rise_time_s = 0.125;
  m.step.settling_time_s = std::numeric_limits<double>::quiet_NaN();  // not settled within the run
  m.step.iae = 0.0625;
  m.step.steady_state_error = -0.001;
  m.step.peak_value = 1.125;
  m.command = {0.375, 0.5};
  std::vector<fopid::hil::AssertionResult> v(3);
  v[0].name = "run_completed";
  v[0].passed = true;
  v[1].name = "never.FAULT";
  v[1].detail = "FAULT at 2 s";
  v[2].name = "metrics.ss_error";
  v[2].detail = "ss_error = undetermined (predicted 0.25), limit |value| <= 0.01";
  v[2].limit = "|value| <= 0.01";
  v[2].measured = std::numeric_limits<double>::quiet_NaN();  // written as null
  v[2].predicted = 0.25;
  return fopid::hil::metrics_json(s, r, m, v);
}

TEST(MetricsFile, ReadsBackWhatWasWritten) {
  const std::string path = write("ok.json", sample().dump(2));
  MetricsRecord m;
  std::string error;
  ASSERT_TRUE(fopid::hil::read_metrics_file(path, m, error)) << error;
  EXPECT_FALSE(m.passed);
  ASSERT_TRUE(m.step.has_value());
  EXPECT_EQ(m.step->overshoot_pct, 12.5);
  EXPECT_EQ(m.step->rise_time_s, 0.125);
  EXPECT_TRUE(std::isnan(m.step->settling_time_s));
  EXPECT_EQ(m.step->iae, 0.0625);
  EXPECT_EQ(m.step->steady_state_error, -0.001);
  EXPECT_EQ(m.step->peak_value, 1.125);
  EXPECT_EQ(m.lost_frames, 6u);  // dropped + replies missing + kernel drops
  EXPECT_EQ(m.field_cmd_min_pu, -0.25);
  EXPECT_EQ(m.field_cmd_max_pu, 4.5);
  EXPECT_EQ(m.command_rms_pu, 0.375);
  EXPECT_EQ(m.saturation_time_s, 0.5);
  ASSERT_EQ(m.assertions.size(), 3u);
  EXPECT_EQ(m.assertions[1].name, "never.FAULT");
  EXPECT_FALSE(m.assertions[1].passed);
  EXPECT_EQ(m.assertions[1].detail, "FAULT at 2 s");
  EXPECT_TRUE(m.assertions[1].limit.empty());
  EXPECT_FALSE(m.assertions[1].measured.has_value()) << "a verdict without a figure has none";
  // A criterion's figures: limit, measured (NaN: not determined) and predicted.
  EXPECT_EQ(m.assertions[2].limit, "|value| <= 0.01");
  ASSERT_TRUE(m.assertions[2].measured.has_value());
  EXPECT_TRUE(std::isnan(*m.assertions[2].measured));
  EXPECT_EQ(m.assertions[2].predicted, 0.25);
}

TEST(MetricsFile, NoStepIsNull) {
  auto j = sample();
  j["step"] = nullptr;
  MetricsRecord m;
  std::string error;
  ASSERT_TRUE(fopid::hil::read_metrics_file(write("nostep.json", j.dump()), m, error)) << error;
  EXPECT_FALSE(m.step.has_value());
}

void expect_refused(const nlohmann::json& j, const std::string& field) {
  const std::string path = write("bad.json", j.dump());
  MetricsRecord m;
  std::string error;
  EXPECT_FALSE(fopid::hil::read_metrics_file(path, m, error)) << field;
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_NE(error.find(field), std::string::npos) << error;
}

TEST(MetricsFile, DamagedFieldsAreNamed) {
  auto j = sample();
  j["step"]["rise_time_s"] = "fast";
  expect_refused(j, "step.rise_time_s");
  j = sample();
  j["frames"]["lost_total"] = -1;
  expect_refused(j, "frames.lost_total");
  j = sample();
  j.erase("passed");
  expect_refused(j, "passed");
  j = sample();
  j["assertions"][0].erase("detail");
  expect_refused(j, "assertions[].detail");
  j = sample();
  j["assertions"][2]["predicted"] = "close";
  expect_refused(j, "assertions[].predicted");
  j = sample();
  j["field_cmd_pu"] = 3;
  expect_refused(j, "field_cmd_pu");
  j = sample();
  j["command"]["at_limits_s"] = "long";
  expect_refused(j, "command.at_limits_s");
  expect_refused(nlohmann::json::array(), "not a JSON object");
}

TEST(MetricsFile, WhatIsNoMetricsFileIsRefused) {
  MetricsRecord m;
  std::string error;
  EXPECT_FALSE(fopid::hil::read_metrics_file((scratch() / "absent.json").string(), m, error));
  EXPECT_NE(error.find("absent.json"), std::string::npos) << error;
  EXPECT_FALSE(fopid::hil::read_metrics_file(scratch().string(), m, error));
  EXPECT_FALSE(fopid::hil::read_metrics_file(write("trunc.json", sample().dump().substr(0, 40)), m, error));
  EXPECT_NE(error.find("JSON"), std::string::npos) << error;
}

}  // namespace
