// fopid-hil-run, fopid-hil-plant and fopid-hil-study given a path that is no scenario file: exit
// 2 with the reason, nothing on stdout, never an abort (an uncaught stream exception did that).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "tests/hil/support/run_command.hpp"

namespace {

using fopid::hil::test::fresh_results_dir;
using fopid::hil::test::run_command;

const std::string kBin = std::string(FOPID_BINARY_DIR) + "/bin/";

void expect_refused(const std::string& command, const std::string& dir, const std::string& needle) {
  const auto r = run_command(command, dir);
  EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
}

}  // namespace

TEST(RunnerCli, ADirectoryOrADeviceAsTheScenarioIsBadInput) {
  const std::string dir = fresh_results_dir("runner_cli_dir");
  const std::string not_a_file = dir + "/scenarios";
  std::filesystem::create_directories(not_a_file);
  expect_refused("'" + kBin + "fopid-hil-run' --no-plot --out '" + dir + "/run' '" + not_a_file + "'", dir, "is a directory");
  expect_refused("'" + kBin + "fopid-hil-plant' --scenario '" + not_a_file + "' --iface vcan0 --out '" + dir + "/p'", dir,
                 "is a directory");
  expect_refused("'" + kBin + "fopid-hil-study' --runs 2 --out '" + dir + "/s' '" + not_a_file + "'", dir, "is a directory");
  expect_refused("'" + kBin + "fopid-hil-run' --no-plot --out '" + dir + "/run' /dev/zero", dir, "is a character device");
  EXPECT_FALSE(std::filesystem::exists(dir + "/run/summary.json"));
}

// A wrong coefficient file or controller argument is found on the host, before the sandbox
// boots: exit 2 naming the scenario and what fopid-ctrl said, and no sandbox folder appears.
TEST(RunnerCli, TheControllerIsCheckedBeforeAnythingBoots) {
  const std::string dir = fresh_results_dir("runner_cli_check");
  const std::string coeffs = dir + "/coeffs";
  ASSERT_EQ(run_command("'" + kBin + "fopid_test_emit_coeffs' '" + coeffs + "'", dir).exit_code, 0);
  std::string text = fopid::hil::test::read_text(coeffs + "/b1.json");
  text = std::regex_replace(text, std::regex("\"checksum\": \"0x[0-9a-f]+\""), "\"checksum\": \"0x00000000\"");
  fopid::hil::test::write_text(coeffs + "/bad_sum.json", text);
  const std::string scenarios = std::string(FOPID_SOURCE_DIR) + "/hil/scenarios/";
  const std::string scenario_text = fopid::hil::test::read_text(scenarios + "bench_b1_10s.json");
  fopid::hil::test::write_text(dir + "/plant_paper.json", fopid::hil::test::read_text(scenarios + "plant_paper.json"));
  auto scenario = [&](const std::string& name, const std::string& coeff, const std::string& rate) {
    std::string t = std::regex_replace(scenario_text, std::regex("\"b1.json\""), "\"" + coeff + "\"");
    t = std::regex_replace(t, std::regex("\"--setpoint-rate\",\\s*\"1000\""), "\"--setpoint-rate\", \"" + rate + "\"");
    const std::string path = dir + "/" + name + ".json";
    fopid::hil::test::write_text(path, t);
    return path;
  };
  const std::string run = "'" + kBin + "fopid-hil-run' --no-plot --coeffs-dir '" + coeffs + "' --out '" + dir + "/run' ";
  expect_refused(run + "'" + scenario("sum", "bad_sum.json", "1000") + "'", dir, "checksum does not match");
  expect_refused(run + "'" + scenario("rate", "b1.json", "-1") + "'", dir, "--setpoint-rate");
  const auto r = run_command(run + "'" + scenario("rate2", "b1.json", "-1") + "'", dir);
  EXPECT_NE(r.err.find("rate2.json: the controller would refuse to start"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/run/sandbox")) << "nothing booted";
}
