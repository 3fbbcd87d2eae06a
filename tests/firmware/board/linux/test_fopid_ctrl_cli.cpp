// fopid-ctrl command line: bad arguments and files exit 2 with a message on stderr and nothing
// on stdout; --help documents frames and timing; interface errors are named.
#include <gtest/gtest.h>

#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <linux/can.h>

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "common/hosted/deployment_profile.hpp"
#include "common/hosted/text_file.hpp"
#include "firmware/app/app_options.hpp"
#include "tests/common/hosted/coeff_fixture.hpp"
#include "tests/common/hosted/kernel_can.hpp"

namespace {

using namespace fopid::hosted::test;

struct CliRun {
  int code = -1;
  std::string out;
  std::string err;
};

std::string slurp(const std::string& path) { return fopid::hosted::read_text_file(path).value_or(""); }

CliRun run(const std::string& args) {
  const std::string bin = std::string(FOPID_BINARY_DIR) + "/bin/fopid-ctrl";
  // Per process: CTest runs the discovered tests in parallel.
  const std::string tag = std::to_string(::getpid());
  const std::string out = std::string(FOPID_BINARY_DIR) + "/cli_out_" + tag + ".txt";
  const std::string err = std::string(FOPID_BINARY_DIR) + "/cli_err_" + tag + ".txt";
  const int st = std::system((bin + " " + args + " >" + out + " 2>" + err).c_str());
  CliRun r;
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

using fopid::hosted::test::kernel_has_af_can;

std::string good_coeffs() { return write_fixture(fixture_json(PidFixture{}), "cli_coeffs.json"); }

void expect_usage_error(const CliRun& r, const std::string& needle) {
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(r.out.empty()) << "stdout must stay empty: " << r.out;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
}

TEST(FopidCtrlCli, NoArgumentsIsAUsageError) { expect_usage_error(run(""), "--can is required"); }

TEST(FopidCtrlCli, UnknownModeAndOptionAreUsageErrors) {
  const std::string c = good_coeffs();
  expect_usage_error(run("--can vcan0 --coeffs " + c + " --mode fast"), "--mode");
  expect_usage_error(run("--can vcan0 --coeffs " + c + " --mode lockstep --bogus"), "bogus");
  expect_usage_error(run("--can vcan0 --coeffs " + c + " --mode lockstep --timeout-periods 0"), "--timeout-periods");
}

TEST(FopidCtrlCli, BadCoefficientFilesAreUsageErrors) {
  expect_usage_error(run("--can vcan0 --coeffs /nonexistent.json --mode lockstep"), "cannot open the coefficient file");
  auto doc = fixture_json(PidFixture{});
  doc["checksum"] = "0x12345678";
  const std::string bad = write_fixture(doc, "cli_bad_coeffs.json");
  expect_usage_error(run("--can vcan0 --coeffs " + bad + " --mode lockstep"), "checksum does not match");
  expect_usage_error(run("--can vcan0 --coeffs " + good_coeffs() + " --mode lockstep --design 3"), "holds 1 design");
}

// Files that are not what a coefficient file can be: exit 2 with the reason, never an abort
// (a JSON number beyond double) or a hang (a device that never ends).
TEST(FopidCtrlCli, UnreadableOrOverflowingCoefficientFilesAreUsageErrors) {
  std::string text = fixture_json(PidFixture{}).dump();
  const auto at = text.find("\"ts_s\":");
  ASSERT_NE(at, std::string::npos);
  text.insert(at + 7, "1e999,\"ts_old\":");
  const std::string path = std::string(FOPID_BINARY_DIR) + "/cli_coeffs_1e999_" + std::to_string(::getpid()) + ".json";
  std::ofstream(path) << text;
  expect_usage_error(run("--can vcan0 --coeffs " + path + " --mode lockstep"), "number overflow");
  expect_usage_error(run("--can vcan0 --coeffs /dev/zero --mode lockstep"), "is a character device");
  expect_usage_error(run("--can vcan0 --coeffs " + std::string(FOPID_BINARY_DIR) + " --mode lockstep"), "is a directory");
}

TEST(FopidCtrlCli, InvalidConfigurationNamesTheOption) {
  expect_usage_error(run("--can vcan0 --coeffs " + good_coeffs() + " --mode lockstep --setpoint-rate -1"),
                     "--setpoint-rate");
  expect_usage_error(run("--can vcan0 --coeffs " + good_coeffs() + " --mode lockstep --safe-level 7"), "--safe-level");
}

TEST(FopidCtrlCli, MissingInterfaceIsNamed) {
  expect_usage_error(run("--can fopidnone3 --coeffs " + good_coeffs() + " --mode lockstep"),
                     "'fopidnone3' does not exist");
}

TEST(FopidCtrlCli, NonCanInterfaceOrKernelWithoutCanIsReported) {
  const CliRun r = run("--can lo --coeffs " + good_coeffs() + " --mode realtime --max-steps 1");
  EXPECT_TRUE(r.out.empty());
  if (kernel_has_af_can()) {
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("not a CAN interface"), std::string::npos) << r.err;
  } else {
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("no SocketCAN support"), std::string::npos) << r.err;
  }
}

// The committed default design was emitted under the default profile: --check accepts it under
// that profile and refuses it, naming the field, under a profile it was not emitted under.
TEST(FopidCtrlCli, ACoefficientFileIsCheckedAgainstItsProfile) {
  const std::string coeffs = std::string(FOPID_SOURCE_DIR) + "/firmware/board/default-design/avr_default_f32.json";
  const auto with_profile = [&](const std::string& edit) {
    auto j = nlohmann::json::parse(fopid::hosted::profile_file_text(fopid::hosted::DeploymentProfile{}));
    if (!edit.empty()) j.merge_patch(nlohmann::json::parse(edit));
    const std::string path = std::string(FOPID_BINARY_DIR) + "/cli_profile_" + std::to_string(::getpid()) + ".json";
    std::ofstream(path) << j.dump();
    return run("--can vcan0 --coeffs " + coeffs + " --mode lockstep --check --profile " + path);
  };
  const CliRun same = with_profile("");
  EXPECT_EQ(same.code, 0) << same.err;
  expect_usage_error(with_profile(R"({"ts_s": 0.002})"), "ts_s is 0.002 in the profile and 0.001 in the coefficient file");
  expect_usage_error(with_profile(R"({"realization": "q31"})"), "realization is q31 in the profile and float32");
  expect_usage_error(with_profile(R"({"limits_pu": [-3, 3]})"), "limits_pu[0]");
  expect_usage_error(with_profile(R"({"bogus": 1})"), "profile.bogus is not a profile key");
  expect_usage_error(run("--can vcan0 --coeffs " + coeffs + " --mode lockstep --check --profile /nonexistent.json"),
                     "cannot read profile file");
}

// fopid-ctrl and fopid-tune leave the derivative where the one profile puts it by default.
TEST(FopidCtrlCli, TheApplicationsDefaultDerivativeIsTheProfiles) {
  EXPECT_EQ(fopid::hosted::DeploymentProfile{}.derivative, "error");
  EXPECT_EQ(fopid::fw::AppOptions{}.derivative_on, fopid::fw::DerivativeOn::error);
}

TEST(FopidCtrlCli, HelpDocumentsFramesAndTiming) {
  const CliRun r = run("--help");
  EXPECT_EQ(r.code, 0);
  for (const char* s : {"0x100 AVR_Measurement", "0x110 AVR_FieldCommand", "0x120 AVR_SetPoint", "0x130 AVR_DesignSelect",
                        "0x140 AVR_Status", "0x141 AVR_Status2", "lockstep", "TIMER_ABSTIME", "SCHED_FIFO",
                        "CRC-8/SAE-J1850", "43.2 %", "Exit codes"}) {
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
  }
}

}  // namespace
