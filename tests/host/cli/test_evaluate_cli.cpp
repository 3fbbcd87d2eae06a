// Runs the built fopid-tune binary: bad input -> exit 2, nothing on stdout, a message naming the
// problem on stderr; good input -> the published values in text, JSON and batch CSV form.
#include <gtest/gtest.h>

#include "cli_run.hpp"
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace {

using namespace fopid::test;

fs::path write(const std::string& name, const std::string& content) {
  const fs::path p = scratch() / name;
  std::ofstream(p, std::ios::binary) << content;
  return p;
}

// each test runs in its own process (gtest_discover_tests), so the per-pid scratch directory is
// private to it; remove it when the process ends
class ScratchCleanup : public ::testing::Environment {
 public:
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(scratch(), ec);
  }
};
[[maybe_unused]] ::testing::Environment* const kCleanup =
    ::testing::AddGlobalTestEnvironment(new ScratchCleanup);

}  // namespace

TEST(CliEvaluate, BadInputExitsTwoWithNamedProblem) {
  expect_usage_error("evaluate --controller pid --gains 1,x,2", "'x' is not a number");
  expect_usage_error("evaluate --controller pid --gains 1,2", "needs 3 values");
  expect_usage_error("evaluate --controller fopid --gains 1,2,3", "needs 5 values");
  expect_usage_error("evaluate --controller pid --gains 1,nan,2", "not a finite number");
  expect_usage_error("evaluate --controller pid --gains 1,-1,2", "ki");
  expect_usage_error("evaluate --controller fopid --gains 1,1,1,0.5,1 --approx oustaloup --band 100,1",
                     "WB < WH");
  expect_usage_error("evaluate --controller fopid --gains 1,1,1,0.5,1 --approx oustaloup --band 1,1",
                     "WB < WH");
  expect_usage_error("evaluate --controller pid --gains 1,1,1 --order 0", "--order 0");
  expect_usage_error("evaluate --controller pid --gains 1,1,1 --order 21", "--order 21");
  expect_usage_error("evaluate --controller pid --gains 1,1,1 --plant /nonexistent/p.json",
                     "cannot read plant file");
  const fs::path neg = write("neg.json", R"({"exciter": {"tau_s": -0.4}})");
  expect_usage_error("evaluate --controller pid --gains 1,1,1 --plant " + neg.string(),
                     "exciter.tau_s");
  const fs::path bad = write("bad.json", "{not json");
  expect_usage_error("evaluate --controller pid --gains 1,1,1 --plant " + bad.string(),
                     "not valid JSON");
  expect_usage_error("evaluate --controller pdi --gains 1,1,1", "--controller");
  expect_usage_error("evaluate --controller pid --gains 1,1,1 --bogus", "--bogus");
  expect_usage_error("evaluate --controller pid", "--gains");
  expect_usage_error("evaluate --controller pid --batch /nonexistent/b.csv", "cannot read");
  expect_usage_error("evaluate --controller pid --batch /tmp", "--batch");
  // Gains that overflow the loop response: refused at once (they used to hang the stability test).
  expect_usage_error("evaluate --controller fopid --gains 1e200,0.3,0.2,0.5,1.8", "cannot be evaluated");
  expect_usage_error("evaluate --controller pid --gains 1e308,0.3,0.2", "cannot be evaluated");
  expect_usage_error("evaluate --controller pid --gains 1,0.3,0.2 --approx discrete --ts 1e-300", "--ts");
}

// In a batch, a row that cannot be evaluated says so in its error column; the other rows stand.
TEST(CliEvaluate, BatchRowThatOverflowsIsReportedInItsRow) {
  const fs::path csv = scratch() / "overflow.csv";
  std::ofstream(csv) << "kp,ki,kd\n1e308,0.3,0.2\n0.124406,0.047737,0.180737\n";
  const CliRun r = run("evaluate --controller pid --batch " + csv.string());
  ASSERT_EQ(r.code, 0) << r.err;
  std::istringstream lines(r.out);
  std::string header, bad, good;
  std::getline(lines, header);
  std::getline(lines, bad);
  std::getline(lines, good);
  EXPECT_NE(bad.find("cannot be evaluated"), std::string::npos) << bad;
  EXPECT_EQ(good.back(), ',') << "a good row has an empty error column: " << good;
}

TEST(CliEvaluate, HelpNamesTheOustaloupConvention) {
  const CliRun r = run("evaluate --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("FOMCON oustafod"), std::string::npos);
  EXPECT_NE(r.out.find("2N+1"), std::string::npos);
}

TEST(CliEvaluate, JsonOfB1WithPaperOustaloup) {
  const CliRun r = run(
      "evaluate --controller fopid --gains 0.963224,0.359946,0.281638,0.549116,1.830795 "
      "--approx oustaloup --order 5 --band 0.01,100 --format json --step");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["wgc_rad_s"].get<double>(), 42.8, 0.428);
  EXPECT_NEAR(j["pm_deg"].get<double>(), 58.7, 0.587);
  EXPECT_TRUE(j["closed_loop_stable"].get<bool>());
  for (const char* k : {"wpc_rad_s", "gm_db", "min_pm_deg", "ms", "slowest_pole", "gain_crossovers",
                        "phase_crossovers", "overshoot_pct", "rise_time_s", "settling_time_s",
                        "steady_state_error", "iae", "itse"}) {
    EXPECT_TRUE(j.contains(k)) << k;
  }
  EXPECT_EQ(j["gain_crossovers"].size(), 3u);
  EXPECT_NE(j["approximation_convention"].get<std::string>().find("FOMCON"), std::string::npos);
}

TEST(CliEvaluate, UnitControllerSensorLoopText) {
  const CliRun r = run("evaluate --controller pid --gains 1,0,0 --loop sensor");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("4.40"), std::string::npos);
  EXPECT_NE(r.out.find("stable"), std::string::npos);
}

TEST(CliEvaluate, BatchKeepsGoingAndReportsErrors) {
  const fs::path csv = write("batch.csv",
                             "kp,ki,kd\n0.124406,0.047737,0.180737\n10,10,0\n1,oops,2\n1,2\n");
  const CliRun r = run("evaluate --controller pid --batch " + csv.string());
  ASSERT_EQ(r.code, 0) << r.err;
  std::istringstream in(r.out);
  std::string header, l1, l2, l3, l4, extra;
  std::getline(in, header);
  std::getline(in, l1);
  std::getline(in, l2);
  std::getline(in, l3);
  std::getline(in, l4);
  EXPECT_FALSE(std::getline(in, extra));
  EXPECT_EQ(header.rfind("kp,ki,kd,wgc_rad_s,pm_deg,wpc_rad_s,gm_db", 0), 0u) << header;
  EXPECT_NE(header.find("closed_loop_stable"), std::string::npos);
  EXPECT_EQ(header.substr(header.size() - 17), ",noise_gain,error");
  EXPECT_NE(l1.find(",3.407"), std::string::npos) << l1;  // A2: 3.40643 rad/s
  EXPECT_NE(l2.find(",false,"), std::string::npos) << l2;  // (10, 10, 0) unstable
  EXPECT_NE(l3.find("'oops' is not a number"), std::string::npos) << l3;
  EXPECT_NE(l4.find("2 fields, the header has 3"), std::string::npos) << l4;
  const auto commas = [](const std::string& s) { return std::count(s.begin(), s.end(), ','); };
  EXPECT_EQ(commas(l1), commas(header));
  EXPECT_EQ(commas(l3), commas(header));
}

TEST(CliEvaluate, BatchHeaderMustMatchController) {
  const fs::path csv = write("batch_bad.csv", "kp,ki,kd\n1,1,1\n");
  expect_usage_error("evaluate --controller fopid --batch " + csv.string(), "header");
}

TEST(CliEvaluate, OutputFileWrittenAtomically) {
  const fs::path out = scratch() / "report.json";
  const CliRun r = run("evaluate --controller pid --gains 1,0.5,0.1 --format json -o " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  const auto j = nlohmann::json::parse(slurp(out));
  EXPECT_NEAR(j["slowest_pole"].get<double>(), -0.51, 0.005);
}

TEST(CliEvaluate, PlantFileAndNoSplitChangeTheAnswer) {
  const std::string b1 = "evaluate --controller fopid --format json "
                         "--gains 0.963224,0.359946,0.281638,0.549116,1.830795 --approx oustaloup --band 0.01,100";
  const auto base = nlohmann::json::parse(run(b1).out);
  // three times the exciter gain (the paper's robustness experiment raises the loop gain)
  const fs::path plant = write("k3.json", R"({"exciter": {"gain": 3.0}})");
  const CliRun k3 = run(b1 + " --plant " + plant.string());
  ASSERT_EQ(k3.code, 0) << k3.err;
  EXPECT_GT(nlohmann::json::parse(k3.out)["wgc_rad_s"].get<double>(),
            base["wgc_rad_s"].get<double>() * 1.2);
  const CliRun direct = run(b1 + " --no-split");
  ASSERT_EQ(direct.code, 0) << direct.err;
  const auto d = nlohmann::json::parse(direct.out);
  EXPECT_NE(d["approximation_convention"].get<std::string>().find("directly"), std::string::npos);
  EXPECT_GT(std::fabs(d["pm_deg"].get<double>() - base["pm_deg"].get<double>()), 5.0);
  expect_usage_error("evaluate --controller fopid --gains 1,1,1,0.5,1.5 --approx refined --no-split",
                     "--no-split");
}

// One deployment profile: a profile file sets what the flags set, a flag overrides the file, and
// the report records the profile it was computed under.
TEST(CliEvaluate, AProfileFileActsLikeItsFlagsAndIsRecorded) {
  const std::string b1 = "evaluate --controller fopid --gains 0.963224,0.359946,0.281638,0.549116,1.830795 "
                         "--approx discrete --format json";
  const fs::path slow = write("profile_2ms.json", R"({"ts_s": 0.002, "realization": "q31"})");
  const CliRun by_file = run(b1 + " --profile " + slow.string());
  const CliRun by_flags = run(b1 + " --ts 0.002 --realization q31");
  const CliRun by_default = run(b1);
  ASSERT_EQ(by_file.code, 0) << by_file.err;
  ASSERT_EQ(by_flags.code, 0) << by_flags.err;
  ASSERT_EQ(by_default.code, 0) << by_default.err;
  const auto f = nlohmann::json::parse(by_file.out), g = nlohmann::json::parse(by_flags.out),
             d = nlohmann::json::parse(by_default.out);
  EXPECT_EQ(f, g);
  EXPECT_NE(f["discrete"]["sampled"]["wgc_rad_s"], d["discrete"]["sampled"]["wgc_rad_s"]);
  EXPECT_EQ(f["profile"]["ts_s"], 0.002);
  EXPECT_EQ(f["profile"]["realization"], "q31");
  EXPECT_EQ(d["profile"]["realization"], "float32");
  // A flag given beside the file wins.
  const auto over = nlohmann::json::parse(run(b1 + " --profile " + slow.string() + " --ts 0.001").out);
  EXPECT_EQ(over["profile"]["ts_s"], 0.001);
  EXPECT_EQ(over["profile"]["realization"], "q31");
  expect_usage_error(b1 + " --profile " + write("bad_profile.json", R"({"ts": 1})").string(), "profile.ts is not a profile key");
}

// Exact fractional operators have no state space to step; the step is the profile's Oustaloup
// model's, and the report says so.
TEST(CliEvaluate, StepWorksWithExactOperators) {
  const CliRun r = run("evaluate --controller fopid --gains 0.963224,0.359946,0.281638,0.549116,1.830795 --step");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("step of the stand-in model: Oustaloup"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("step: overshoot"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(
      run("evaluate --controller fopid --gains 0.963224,0.359946,0.281638,0.549116,1.830795 --step --format json").out);
  EXPECT_TRUE(j["overshoot_pct"].is_number());
  EXPECT_NE(j["step_model"].get<std::string>().find("Oustaloup"), std::string::npos);
}
