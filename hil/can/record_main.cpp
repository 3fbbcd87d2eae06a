// fopid-bus-record: records every frame on a CAN interface into a candump -L log, reading in
// batches (hil/can/bus_recorder.hpp) so that recording costs the bus almost nothing even in a
// UML guest. Stops on SIGINT or SIGTERM, reads what is still queued, then renames the log into
// place (it is never left half-written).
//   fopid-bus-record --iface vcan0 --out bus.log [--batch-ms 20]
// Exit codes: 0 recorded, 1 socket or file failure, 2 bad arguments, 3 the kernel dropped frames
// because the receive queue overflowed (the log is written, and incomplete: stderr says how
// many frames are missing).
#include <CLI/CLI.hpp>
#include <time.h>

#include <algorithm>
#include <csignal>
#include <memory>
#include <cstdio>
#include <string>
#include <vector>

#include "common/hosted/guarded_main.hpp"
#include "common/hosted/atomic_file.hpp"
#include "common/hosted/command_line.hpp"
#include "common/hosted/ready_file.hpp"
#include "common/hosted/socketcan.hpp"
#include "hil/can/bus_recorder.hpp"
#include "hil/can/candump_log.hpp"
#include "hil/can/recording_tool.hpp"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

double mono_ms() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

}  // namespace

static int program_main(int argc, char** argv) {
  CLI::App app{"fopid-bus-record: record a CAN bus into a candump -L log, in batches"};
  std::string iface, out_path, ready_path;
  int batch_ms = 20;
  app.add_option("--iface", iface, "CAN interface")->required();
  app.add_option("--out", out_path, "candump -L log to write")->required();
  app.add_option("--batch-ms", batch_ms, "longest pause between two reads, ms")->check(CLI::Range(1, 1000));
  app.add_option("--ready", ready_path,
                 "create this (empty) file once the socket listens, so a script can start the senders after it");
  if (const auto code = fopid::hosted::parse_command_line(app, argc, argv, "fopid-bus-record")) return *code;
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);

  fopid::hosted::SocketCan sock;
  if (const int code = fopid::hil::open_bus("fopid-bus-record", iface, sock)) return code;
  std::string error;
  fopid::hil::BatchReader reader(sock, iface);
  // 1 KiB is above a classic CAN frame's socket-buffer footprint, so this undercounts capacity.
  const int queue_bytes = sock.enlarge_receive_queue(8 << 20);
  const double capacity_frames = std::max(16.0, queue_bytes / 1024.0);

  const auto log = fopid::hil::open_log("fopid-bus-record", out_path);
  if (!log) return 1;
  // Every frame sent from now on is queued for us.
  if (!ready_path.empty() && !fopid::hosted::create_ready_file(ready_path, error)) {
    std::fprintf(stderr, "fopid-bus-record: %s\n", error.c_str());
    return 1;
  }
  std::FILE* out = log->stream();
  static char buffer[1 << 20];
  std::setvbuf(out, buffer, _IOFBF, sizeof buffer);

  std::vector<fopid::hil::LoggedFrame> batch;
  batch.reserve(fopid::hil::BatchReader::kBatch);
  std::uint64_t frames = 0;
  double last_ms = mono_ms();
  bool failed = false;
  auto write_batch = [&] {
    for (const auto& f : batch) {
      const std::string line = fopid::hil::format_candump_line(f.time_us, f.iface, f.frame);
      std::fputs(line.c_str(), out);
      std::fputc('\n', out);
    }
    frames += batch.size();
    batch.clear();
  };
  while (g_stop == 0) {
    const int n = reader.read(batch, 200, error);
    if (n < 0) {
      failed = true;
      break;
    }
    write_batch();
    if (n == static_cast<int>(fopid::hil::BatchReader::kBatch)) continue;  // more is queued
    // Sleep for a quarter of the queue at the rate just seen, at most batch_ms.
    const double now = mono_ms();
    const double rate_per_ms = n / std::max(0.01, now - last_ms);
    last_ms = now;
    const double sleep_ms = std::clamp(capacity_frames / 4.0 / std::max(rate_per_ms, 1e-3), 1.0, static_cast<double>(batch_ms));
    const timespec pause{0, static_cast<long>(sleep_ms * 1e6)};
    if (g_stop == 0) nanosleep(&pause, nullptr);
  }
  // Whatever arrived before the stop signal is still queued.
  while (!failed) {
    const int n = reader.read(batch, -1, error);
    if (n < 0) failed = true;
    write_batch();
    if (n <= 0) break;
  }
  // What was logged before a read failure is kept: it shows the bus up to the failure.
  std::string write_error;
  try {
    log->commit();
  } catch (const fopid::hosted::FileError& e) {
    write_error = e.what();
  }
  if (failed) {
    std::fprintf(stderr, "fopid-bus-record: %s\n", error.c_str());
    return 1;
  }
  if (!write_error.empty()) {
    std::fprintf(stderr, "fopid-bus-record: %s\n", write_error.c_str());
    return 1;
  }
  if (reader.kernel_drops() != 0) {
    std::fprintf(stderr, "fopid-bus-record: the kernel dropped %u frames (receive queue of %d bytes overflowed); %s lacks them\n",
                 reader.kernel_drops(), queue_bytes, out_path.c_str());
    return 3;
  }
  return 0;
}

int main(int argc, char** argv) {
  return fopid::hosted::guarded_main("fopid-bus-record", [&] { return program_main(argc, argv); });
}
