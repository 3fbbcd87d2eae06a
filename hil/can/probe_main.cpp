// fopid-can-probe: the harness's own SocketCAN client, used to prove a sandbox's vcan works
// end to end with can-utils on the other side.
//   fopid-can-probe send --iface vcan0 --id 0x1A5 --count 20 [--interval-us 500]
//     frame k carries k as a little-endian uint32 in bytes 0..3 and its complement in 4..7
//   fopid-can-probe recv --iface vcan0 --count 20 --out FILE [--timeout-ms 2000]
//     writes the first COUNT frames as a candump -L log; exits 1 if fewer arrive in time
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <thread>

#include "common/hosted/guarded_main.hpp"
#include "common/hosted/atomic_file.hpp"
#include "common/hosted/command_line.hpp"
#include "common/hosted/socketcan.hpp"
#include "hil/can/candump_log.hpp"
#include "hil/can/recording_tool.hpp"

static int program_main(int argc, char** argv) {
  CLI::App app{"fopid-can-probe: send or record numbered CAN frames through SocketCAN"};
  app.require_subcommand(1);
  std::string iface;
  std::uint32_t id = 0x1A5;
  unsigned count = 20;
  unsigned interval_us = 500;
  unsigned timeout_ms = 2000;
  std::string out_path;
  auto* send = app.add_subcommand("send", "send COUNT numbered frames");
  send->add_option("--iface", iface, "CAN interface")->required();
  send->add_option("--id", id, "standard CAN ID")->check(CLI::Range(0u, 0x7FFu));
  send->add_option("--count", count, "number of frames")->check(CLI::Range(1u, 1000000u));
  send->add_option("--interval-us", interval_us, "pause between frames, microseconds");
  auto* recv = app.add_subcommand("recv", "record COUNT frames into a candump -L log");
  recv->add_option("--iface", iface, "CAN interface")->required();
  recv->add_option("--count", count, "number of frames")->check(CLI::Range(1u, 1000000u));
  recv->add_option("--timeout-ms", timeout_ms, "give up after this long without a frame");
  recv->add_option("--out", out_path, "log file")->required();
  if (const auto code = fopid::hosted::parse_command_line(app, argc, argv, "fopid-can-probe")) return *code;
  fopid::hosted::SocketCan sock;
  if (const int code = fopid::hil::open_bus("fopid-can-probe", iface, sock)) return code;
  if (send->parsed()) {
    for (unsigned k = 0; k < count; ++k) {
      fopid::can::Frame f;
      f.id = id;
      f.dlc = 8;
      for (unsigned b = 0; b < 4; ++b) {
        f.data[b] = static_cast<std::uint8_t>(k >> (8 * b));
        f.data[b + 4] = static_cast<std::uint8_t>(~(k >> (8 * b)));
      }
      if (!sock.send(f)) {
        std::fprintf(stderr, "fopid-can-probe: %s\n", sock.last_error().c_str());
        return 1;
      }
      if (interval_us > 0) std::this_thread::sleep_for(std::chrono::microseconds(interval_us));
    }
    return 0;
  }
  const auto out = fopid::hil::open_log("fopid-can-probe", out_path);
  if (!out) return 1;
  unsigned got = 0;
  while (got < count) {
    fopid::can::Frame f;
    std::uint64_t t_us = 0;
    const auto r = sock.receive(f, static_cast<std::int64_t>(timeout_ms) * 1000, &t_us);
    if (r == fopid::hosted::RxResult::error) {
      std::fprintf(stderr, "fopid-can-probe: %s\n", sock.last_error().c_str());
      return 1;
    }
    if (r == fopid::hosted::RxResult::timeout) break;
    out->write(fopid::hil::format_candump_line(t_us, iface, f) + '\n');
    ++got;
  }
  try {
    out->commit();
  } catch (const fopid::hosted::FileError& e) {
    std::fprintf(stderr, "fopid-can-probe: %s\n", e.what());
    return 1;
  }
  if (got < count) {
    std::fprintf(stderr, "fopid-can-probe: only %u of %u frames arrived within %u ms\n", got, count, timeout_ms);
    return 1;
  }
  if (sock.rx_dropped() != 0) std::fprintf(stderr, "fopid-can-probe: kernel dropped %u frames\n", sock.rx_dropped());
  return 0;
}

int main(int argc, char** argv) {
  return fopid::hosted::guarded_main("fopid-can-probe", [&] { return program_main(argc, argv); });
}
