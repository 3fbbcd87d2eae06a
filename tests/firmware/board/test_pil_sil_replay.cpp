// Processor-in-the-loop replay of a SIL golden scenario. The fixture `pil_sil_golden_record` runs
// fopid-ctrl (the host build of the application, here with the PIL image's own table) against the
// plant over vcan in lockstep and records the bus as the plant saw it (candump -L, frames.log).
// This test takes every frame the controller received (AVR_Measurement, AVR_SetPoint,
// AVR_DesignSelect: the DBC's messages whose receiver is the controller) in bus order and gives
// each to the control step it belonged to in lockstep (step 0 is INIT before any frame; step k
// sees every frame up to and including the k-th measurement). fopid-hil-run starts fopid-ctrl
// and the plant together: when the controller opens its socket late, the first frames of the log
// never reached it; ctrl_stats.json's frames_received says how many, and they are dropped (the
// INIT step's command is then in the log, and the comparison starts at step 0). Then
//   1. replays that stream through the same application in this process (the host build of the
//      PIL reference) and requires the SIL's AVR_FieldCommand frames byte for byte: this proves
//      the reconstruction of the controller's input is exact;
//   2. replays it in QEMU on the MPS2 image of this test and requires the same command frames,
//      byte for byte. Q31: integer arithmetic, bit-exact by specification. float32: bit-exact
//      because FMA contraction is controlled: off on the target (-ffp-contract=off, see
//      toolchains/cpu/cortex-m4f.cmake) and in this test, and the x86-64 host build has no FMA
//      instructions at its baseline, so both sides perform the same IEEE-754 binary32 operations.
// Status frames are not compared: in SIL they carry the host's wall-clock loop time.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/can/avr_messages.hpp"
#include "firmware/board/common/app_instance.hpp"
#include "firmware/board/pil/frame_record.hpp"
#include "firmware/board/pil/replay_hal.hpp"
#include "firmware/board/pil/replay_loop.hpp"
#include "tests/firmware/board/qemu_run.hpp"

namespace pil = fopid::board::pil;
namespace can = fopid::can;
namespace fs = std::filesystem;

namespace {

constexpr std::uint32_t kTailPeriods = 5;  // as the image (pil_main.cpp)

// candump -L: "(seconds) iface ID#DATA"; 3 hex digits = standard, 8 = extended identifier.
bool parse_candump_line(const std::string& line, can::Frame& f) {
  std::istringstream ls(line);
  std::string stamp, iface, body;
  if (!(ls >> stamp >> iface >> body)) return false;
  const auto hash = body.find('#');
  if (hash == std::string::npos) return false;
  const std::string id = body.substr(0, hash);
  std::string data = body.substr(hash + 1);
  if (id.size() != 3 && id.size() != 8) return false;
  if (!data.empty() && data[0] == 'R') return false;  // remote frames do not occur in this protocol
  if (data.size() % 2 != 0 || data.size() > 16) return false;
  f = can::Frame{};
  const unsigned long raw = std::stoul(id, nullptr, 16);
  f.extended = id.size() == 8;
  f.error = f.extended && (raw & 0x20000000ul) != 0;
  f.id = static_cast<std::uint32_t>(raw & 0x1FFFFFFFul);
  f.dlc = static_cast<std::uint8_t>(data.size() / 2);
  for (std::size_t i = 0; i < f.dlc; ++i) f.data[i] = static_cast<std::uint8_t>(std::stoul(data.substr(2 * i, 2), nullptr, 16));
  return true;
}

bool to_controller(const can::Frame& f) {
  if (f.error || f.extended) return false;
  for (const can::MessageSpec* m : can::avr::kAllMessages) {
    if (m->id == f.id) return m->receiver == can::Node::ctrl;
  }
  return false;
}

struct Golden {
  std::vector<pil::FrameRecord> input;    // what the controller received, stamped with its step
  std::vector<can::Frame> commands;       // AVR_FieldCommand frames the SIL controller sent
  std::size_t measurements = 0;           // measurements the controller received
  std::size_t controller_bound = 0;       // frames in the log addressed to the controller
  std::size_t skipped = 0;                // of those, sent before the controller listened
  bool skipped_before_first_command = true;
};

// `skip`: the controller opened its socket after the plant had sent the first `skip` frames
// addressed to it (fopid-hil-run starts both; the plant's handshake then repeats until answered).
// Those frames are the earliest of the log and never reached the controller.
Golden load_golden(const fs::path& log, std::uint32_t period_us, std::size_t skip) {
  Golden g;
  std::ifstream in(log);
  EXPECT_TRUE(in.good()) << "no SIL golden log " << log << " (fixture pil_sil_golden_record)";
  std::string line;
  while (std::getline(in, line)) {
    can::Frame f;
    if (!parse_candump_line(line, f)) {
      ADD_FAILURE() << "unreadable candump line: " << line;
      continue;
    }
    if (to_controller(f)) {
      ++g.controller_bound;
      if (g.skipped < skip) {
        ++g.skipped;
        g.skipped_before_first_command = g.skipped_before_first_command && g.commands.empty();
        continue;
      }
      // Frames up to and including the k-th measurement belong to step k (step 0: INIT).
      const std::size_t step = g.measurements + 1;
      g.input.push_back({static_cast<std::uint32_t>(step * period_us), f});
      if (f.id == can::avr::kMeasurement.id) ++g.measurements;
    } else if (!f.error && !f.extended && f.id == can::avr::kFieldCommand.id) {
      g.commands.push_back(f);
    }
  }
  return g;
}

// Command frames of a replay from step `first_step` on.
std::vector<can::Frame> commands_of(const std::vector<pil::FrameRecord>& out, std::uint32_t first_us) {
  std::vector<can::Frame> c;
  for (const auto& r : out) {
    if (r.time_us >= first_us && !r.frame.error && !r.frame.extended && r.frame.id == can::avr::kFieldCommand.id) {
      c.push_back(r.frame);
    }
  }
  return c;
}

bool same(const can::Frame& a, const can::Frame& b) {
  if (a.id != b.id || a.dlc != b.dlc) return false;
  for (std::size_t i = 0; i < a.dlc; ++i) {
    if (a.data[i] != b.data[i]) return false;
  }
  return true;
}

// Index of the first differing command, or the common length when the common part agrees.
std::size_t first_difference(const std::vector<can::Frame>& a, const std::vector<can::Frame>& b) {
  const std::size_t n = std::min(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (!same(a[i], b[i])) return i;
  }
  return n;
}

struct NoProbe {
  void begin() {}
  void end(std::size_t) {}
};

TEST(PilSilReplay, TargetReproducesTheSilGoldenCommandFrames) {
  const std::uint32_t period_us = fopid::board::board_app_config().period_us;
  const fs::path run = fs::path(FOPID_SIL_GOLDEN_DIR) / FOPID_SIL_GOLDEN_NAME;
  // The controller must have received the frames of the log (all but a prefix sent before it
  // listened) and stepped once per measurement (no idle step): otherwise the log is not its input.
  std::ifstream stats_in(run / "ctrl_stats.json");
  ASSERT_TRUE(stats_in.good()) << "no ctrl_stats.json in " << run;
  const auto stats = nlohmann::json::parse(stats_in);
  const auto received = stats["socket"]["frames_received"].get<std::size_t>();
  const Golden all = load_golden(run / "frames.log", period_us, 0);
  ASSERT_LE(received, all.controller_bound);
  const Golden g = load_golden(run / "frames.log", period_us, all.controller_bound - received);
  EXPECT_TRUE(g.skipped_before_first_command) << "frames missed after the controller answered";
  ASSERT_EQ(stats["idle_steps"].get<std::size_t>(), 0u);
  ASSERT_EQ(stats["steps"].get<std::size_t>(), g.measurements + 1);
  // The scenario must move the loop: 3 s at 1 kHz with a set-point step.
  ASSERT_GE(g.measurements, 3000u);
  // The plant starts listening after fopid-ctrl's INIT step (step 0, before any frame), so its
  // log normally holds one command per measurement; if it was already listening, INIT's command
  // is in the log too and the comparison starts at step 0.
  ASSERT_GE(g.commands.size(), g.measurements);
  ASSERT_LE(g.commands.size(), g.measurements + 1);
  const std::uint32_t first_us = g.commands.size() == g.measurements ? period_us : 0u;
  std::size_t distinct = 0;
  for (std::size_t i = 1; i < g.commands.size(); ++i) {
    distinct += (g.commands[i].data[0] != g.commands[i - 1].data[0] || g.commands[i].data[2] != g.commands[i - 1].data[2]) ? 1u : 0u;
  }
  EXPECT_GT(distinct, 100u) << "the command must change over the scenario";

  // 1. Host build of the PIL reference, same application, same table, same stream.
  std::vector<pil::FrameRecord> host_out(g.input.size() * 4 + 64);
  pil::ReplayHal hal(g.input.data(), g.input.size(), host_out.data(), host_out.size());
  auto app = std::make_unique<fopid::board::AppInstance>(hal, fopid::board::board_app_config());
  NoProbe probe;
  pil::run_replay(*app, hal, period_us, kTailPeriods, probe);
  ASSERT_EQ(hal.dropped_transmits(), 0u);
  host_out.resize(hal.output_count());
  const auto host_cmds = commands_of(host_out, first_us);
  ASSERT_GE(host_cmds.size(), g.commands.size());
  EXPECT_EQ(first_difference(host_cmds, g.commands), g.commands.size())
      << "the host replay differs from the SIL run: the input reconstruction is wrong";

  // 2. The image in QEMU.
  const std::string board = FOPID_PIL_BOARD;
  const fs::path dir = fs::temp_directory_path() / ("fopid_pil_sil_" + board + "_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  {
    std::ofstream f(dir / "in.bin", std::ios::binary);
    for (const auto& r : g.input) {
      std::uint8_t b[pil::kRecordBytes];
      pil::encode_record(r, b);
      f.write(reinterpret_cast<const char*>(b), sizeof b);
    }
  }
  const auto result = fopid::test::run_qemu(board, fopid::test::image_path(board, FOPID_PIL_IMAGE),
                                            {"in=" + (dir / "in.bin").string(), "out=" + (dir / "out.bin").string()});
  ASSERT_EQ(result.exit_status, 0) << result.console;
  std::cout << result.console;
  const std::vector<char> bytes = fopid::test::read_file(dir / "out.bin");
  ASSERT_EQ(bytes.size() % pil::kRecordBytes, 0u);
  std::vector<pil::FrameRecord> target_out(bytes.size() / pil::kRecordBytes);
  for (std::size_t i = 0; i < target_out.size(); ++i) {
    ASSERT_TRUE(pil::decode_record(reinterpret_cast<const std::uint8_t*>(bytes.data()) + i * pil::kRecordBytes, target_out[i]));
  }
  const auto target_cmds = commands_of(target_out, first_us);
  ASSERT_GE(target_cmds.size(), g.commands.size());
  EXPECT_EQ(first_difference(target_cmds, g.commands), g.commands.size()) << "QEMU differs from the SIL golden";
  EXPECT_EQ(target_cmds.size(), host_cmds.size());
  EXPECT_EQ(first_difference(target_cmds, host_cmds), host_cmds.size()) << "QEMU differs from the host build";
  std::printf("[ pil-sil  ] %s %s: %zu SIL command frames reproduced bit for bit (host build and QEMU); "
              "%zu frames sent before fopid-ctrl listened\n",
              board.c_str(), FOPID_SIL_GOLDEN_NAME, g.commands.size(), g.skipped);
  fs::remove_all(dir);
}

}  // namespace
