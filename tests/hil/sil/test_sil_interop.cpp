// Interop with stock can-utils clients inside the vcan sandbox: fopid-ctrl (lockstep, B2 PID) is
// enabled by an AVR_SetPoint sent with `cansend`, fed a measurement log in candump -L format
// replayed by `canplayer`, and the whole bus is recorded with `candump -L`. The controller must
// answer every replayed measurement with a valid AVR_FieldCommand in RUN whose value is the one
// the common runtime law gives for the same inputs, and report RUN without bad frames in
// AVR_Status.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "common/can/avr_codec.hpp"
#include "common/can/e2e.hpp"
#include "common/runtime/controller.hpp"
#include "hil/can/candump_log.hpp"
#include "common/hosted/coeff_file.hpp"
#include "tests/hil/support/run_command.hpp"

namespace {

namespace avr = fopid::can::avr;
using namespace fopid::hil::test;

const std::string kBin = std::string(FOPID_BINARY_DIR) + "/bin";
const std::string kCoeffs = std::string(FOPID_SIL_DIR) + "/coeffs/b2.json";

constexpr int kFrames = 300;
constexpr float kMeasured_pu = 0.95f;
constexpr float kSetPoint_pu = 1.0f;

std::string hex_of(const fopid::can::Frame& f) {
  std::string s;
  char b[4];
  for (int i = 0; i < f.dlc; ++i) {
    std::snprintf(b, sizeof b, "%02X", f.data[i]);
    s += b;
  }
  return s;
}

TEST(SilInterop, CansendCanplayerAndCandumpDriveTheController) {
  const std::string dir = fresh_results_dir("sil_interop");
  // The measurement log: kFrames frames 1 ms apart, rolling counters, valid CRC, recorded on an
  // interface named rec0 that canplayer maps onto the sandbox's vcan.
  std::string log;
  for (int k = 0; k < kFrames; ++k) {
    const auto f = avr::encode(avr::Measurement{kMeasured_pu}, static_cast<std::uint8_t>(k % 16));
    log += fopid::hil::format_candump_line(1000000u + 1000u * static_cast<std::uint64_t>(k), "rec0", f) + "\n";
  }
  write_text(dir + "/measurements.log", log);
  const auto sp = avr::encode(avr::SetPoint{kSetPoint_pu, true}, 0);
  const std::string script =
      "set -e\n"
      "cd \"$FOPID_RESULTS_DIR\"\n"
      // Readiness: fopid-ctrl's first (INIT) step sends one command; the set-point must not be
      // sent before its socket exists (a loaded guest takes longer than any fixed sleep).
      "candump -L -n 1 -T 30000 \"$FOPID_CAN_IFACE,110:7FF\" > ready.log 2>&1 &\n"
      "ready=$!\n"
      "sleep 0.3\n"
      "'" + kBin + "/fopid-ctrl' --can \"$FOPID_CAN_IFACE\" --coeffs '" + kCoeffs +
      "' --mode lockstep --setpoint-rate 1000 --field-min -5 --field-max 5 --idle-step-ms 0 --quiet "
      "--stats ctrl_stats.json > ctrl.log 2>&1 &\n"
      "ctrl=$!\n"
      "wait $ready\n"
      "grep -q '110#' ready.log || { echo 'fopid-ctrl sent no INIT command' >&2; exit 5; }\n"
      // Completion: the controller may lag the 1 kHz replay in a loaded guest (it is lockstep and
      // loses nothing, but it must not be stopped early); wait for its kFrames replies.
      "candump -n " + std::to_string(kFrames) + " -T 30000 \"$FOPID_CAN_IFACE,110:7FF\" > /dev/null 2>&1 &\n"
      "replies=$!\n"
      // The record: candump ends by itself 5 s after the bus fell silent (lockstep: no frames
      // after the last reply), so it has printed everything it queued; SIGINT would drop that.
      "candump -L -r 1048576 -T 5000 \"$FOPID_CAN_IFACE\" > candump.log 2> candump.err &\n"
      "dump=$!\n"
      "sleep 0.3\n"
      "cansend \"$FOPID_CAN_IFACE\" 120#" + hex_of(sp) + "\n"
      "sleep 0.05\n"
      "canplayer -I measurements.log \"$FOPID_CAN_IFACE=rec0\"\n"
      "wait $replies || true\n"
      "wait $dump || true\n"
      "kill -INT $ctrl; wait $ctrl; echo $? > ctrl.rc\n";
  write_text(dir + "/script.sh", script);
  const auto r = run_sandboxed(kBin + "/fopid-vcan-sandbox", dir);
  ASSERT_EQ(r.exit_code, 0) << "stdout:\n" << r.out << "\nstderr:\n" << r.err;
  EXPECT_EQ(read_text(dir + "/ctrl.rc"), "0\n") << read_text(dir + "/ctrl.log");

  std::vector<fopid::can::Frame> meas, cmds, status, before;  // before: commands ahead of any measurement
  bool saw_setpoint = false;
  std::istringstream in(read_text(dir + "/candump.log"));
  std::string line;
  while (std::getline(in, line)) {
    std::string error;
    const auto f = fopid::hil::parse_candump_line(line, error);
    ASSERT_TRUE(f.has_value()) << error << ": " << line;
    if (f->frame.id == avr::kSetPoint.id) {
      saw_setpoint = true;
      EXPECT_TRUE(meas.empty()) << "the set-point was sent before the replay";
    }
    if (f->frame.id == avr::kMeasurement.id) meas.push_back(f->frame);
    if (f->frame.id == avr::kFieldCommand.id) (meas.empty() ? before : cmds).push_back(f->frame);
    // The recorder starts after fopid-ctrl's INIT command (readiness), so `before` stays empty
    // unless the guest reorders; it is checked all the same.
    if (f->frame.id == avr::kStatus.id) status.push_back(f->frame);
  }
  EXPECT_TRUE(saw_setpoint);
  // fopid-ctrl takes its INIT step before the first frame: at most that one command, in
  // WAIT_FOR_MEASUREMENT, precedes the replay.
  ASSERT_LE(before.size(), 1u);
  for (const auto& f : before) {
    avr::FieldCommand c{};
    ASSERT_EQ(avr::decode(f, c), avr::DecodeStatus::ok);
    EXPECT_EQ(c.state, 1);
  }
  ASSERT_EQ(meas.size(), static_cast<std::size_t>(kFrames)) << "candump (1 MiB buffer) or canplayer lost frames";
  ASSERT_EQ(cmds.size(), static_cast<std::size_t>(kFrames)) << "lockstep: one command per measurement";

  // The expected commands: RUN entered on the first measurement with the set-point ramp starting
  // at the measurement (bumpless, command 0 = the safe level), the 1000 pu/s ramp reaches 1.0 pu
  // in that first step; then u_k = law(e) every step, clamped to +-5 pu, 0.001 pu on the wire.
  const fopid::hosted::CoeffFile c = fopid::hosted::load_coeff_file(kCoeffs);
  std::string error;
  fopid::runtime::Controller<fopid::runtime::Float32> law(c.f32.at(0));
  law.start(0.0f, 0.0f);
  avr::Measurement m{};
  ASSERT_EQ(avr::decode(meas[0], m), avr::DecodeStatus::ok);
  const float e = kSetPoint_pu - m.terminal_voltage_pu;
  fopid::can::E2eReceiver rx(1);
  if (!before.empty()) rx.check(before.front(), avr::kFieldCommand);  // the counter runs on
  double max_cmd = 0.0;
  for (int k = 0; k < kFrames; ++k) {
    ASSERT_EQ(rx.check(cmds[static_cast<std::size_t>(k)], avr::kFieldCommand).status, fopid::can::E2eStatus::ok) << k;
    avr::FieldCommand got{};
    ASSERT_EQ(avr::decode(cmds[static_cast<std::size_t>(k)], got), avr::DecodeStatus::ok) << k;
    EXPECT_EQ(got.state, 2) << "RUN expected at command " << k;
    const float u = std::clamp(law.step(e), -5.0f, 5.0f);
    avr::FieldCommand want{};
    avr::decode(avr::encode(avr::FieldCommand{u, 2}, 0), want);
    EXPECT_EQ(got.field_voltage_pu, want.field_voltage_pu) << "command " << k;
    max_cmd = std::max(max_cmd, static_cast<double>(got.field_voltage_pu));
  }
  EXPECT_GT(max_cmd, 1.0) << "the 0.05 pu error must visibly move the field command";
  ASSERT_FALSE(status.empty());
  avr::Status st{};
  ASSERT_EQ(avr::decode(status.back(), st), avr::DecodeStatus::ok);
  EXPECT_EQ(st.state, 2);
  EXPECT_EQ(st.fault_flags, 0);
  EXPECT_EQ(st.bad_frames, 0);
  EXPECT_EQ(st.missed_frames, 0);
}

}  // namespace
