// fopid-ctrl: the AVR controller on Linux over SocketCAN. Loads a coefficient file written by
// `fopid-tune emit`, runs fopid::fw::ControlApp with the runtime controller, in lockstep (SIL)
// or real-time mode. Bad arguments or files: message on stderr, nothing on stdout, exit code 2.
#include <sched.h>
#include <sys/mman.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "common/can/bus_load.hpp"
#include "common/runtime/controller.hpp"
#include "firmware/app/control_app.hpp"
#include "firmware/app/q31_law.hpp"
#include "firmware/board/linux/coeff_file.hpp"
#include "firmware/board/linux/jitter_stats.hpp"
#include "firmware/board/linux/linux_hal.hpp"
#include "firmware/board/linux/runner.hpp"
#include "firmware/board/linux/rx_filters.hpp"
#include "firmware/board/linux/socketcan.hpp"

namespace {

namespace lc = fopid::board::linux_can;
namespace fw = fopid::fw;
namespace rt = fopid::runtime;

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

struct Options {
  std::string iface;
  std::string coeffs;
  std::string mode;
  int design = 0;
  int timeout_periods = 3;
  int recovery = 0;
  int max_delta = 3;
  std::string safe = "ramp";
  float safe_level = 0.0f;
  float safe_ramp = 2.0f;
  float field_min = 0.0f;
  float field_max = 0.0f;
  bool field_min_set = false;
  bool field_max_set = false;
  float setpoint = 1.0f;
  float setpoint_rate = 0.5f;
  bool enable = false;
  std::string derivative = "error";
  std::uint64_t max_steps = 0;
  double duration_s = 0.0;
  int idle_step_ms = 100;
  long overrun_budget_us = -1;
  int priority = 80;
  std::string stats;
  bool quiet = false;
};

constexpr const char* kFooter = R"(Frames (classic CAN, 11-bit identifiers, defined in common/can/avr.dbc):
  receives 0x100 AVR_Measurement   5 bytes, every period: terminal voltage, 24 bit, 2^-22 pu
           0x120 AVR_SetPoint      5 bytes, 10 Hz: voltage reference 24 bit, 2^-22 pu, enable bit
           0x130 AVR_DesignSelect  3 bytes, on event: index of a design in the coefficient file
  sends    0x110 AVR_FieldCommand  4 bytes, every step: field voltage 0.001 pu (signed), state
           0x140 AVR_Status        8 bytes, every 10 steps: state, fault flags, frame counters, loop time
           0x141 AVR_Status2       8 bytes, every 100 steps: design, max loop time, error frames, drops
  Every frame: byte 0 CRC-8/SAE-J1850 (poly 0x1D, init 0xFF, xorout 0xFF) over the message's E2E
  data id (2 bytes, low first) and bytes 1..DLC-1; rolling counter 0..15 in bits 8..11. Frames
  with a wrong length, CRC, counter jump or out-of-range value put the controller in FAULT.
  Bus load at 1 kHz on 500 kbit/s: {:.1f} % worst case with stuff bits, {:.1f} % without.

Timing:
  lockstep  one step per received AVR_Measurement; step time k * ts_s (simulated), so runs are
            deterministic; the command for measurement k is sent before measurement k+1 is read.
            With no measurement for --idle-step-ms of wall time one step is taken anyway, so a
            silent plant ends in the measurement-timeout fault. There is no wall clock in a
            step: the loop time reads 0 (St_LoopTimeMax too) and loop-time overruns cannot occur.
  realtime  clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME) on a grid of ts_s; SCHED_FIFO at
            --priority and mlockall when permitted, otherwise a warning; wake-up latency statistics
            (min, mean, p50, p99, max in us; missed releases) in the summary and in --stats.

States: INIT, WAIT_FOR_MEASUREMENT, RUN, FAULT (state numbers 0..3 on the bus).
Exit codes: 0 finished (stop signal, --max-steps or --duration-s), 1 runtime failure (no SocketCAN
in this kernel, bus error), 2 bad arguments or coefficient file.)";

std::string option_of(const char* field) {
  const std::string f = field;
  if (f == "timeout_periods") return "--timeout-periods";
  if (f == "max_delta_counter") return "--max-delta";
  if (f == "field_min_pu") return "--field-min";
  if (f == "field_max_pu") return "--field-max";
  if (f == "safe_field_pu") return "--safe-level";
  if (f == "safe_ramp_pu_per_s") return "--safe-ramp";
  if (f == "setpoint_rate_pu_per_s") return "--setpoint-rate";
  if (f == "initial_setpoint_pu") return "--setpoint";
  if (f == "period_us") return "ts_s of the coefficient file";
  return f;
}

bool write_atomically(const std::string& path, const std::string& content, std::string& error) {
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      error = "cannot write " + tmp;
      return false;
    }
    out << content;
    if (!out.flush()) {
      error = "cannot write " + tmp;
      return false;
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    error = "cannot rename " + tmp + " to " + path + ": " + ec.message();
    return false;
  }
  return true;
}

struct RtSetup {
  bool sched_fifo = false;
  bool mlocked = false;
};

RtSetup setup_realtime(int priority, bool quiet) {
  RtSetup s;
  if (::mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
    s.mlocked = true;
  } else if (!quiet) {
    std::cerr << "fopid-ctrl: warning: mlockall failed (" << std::strerror(errno)
              << "); page faults may delay steps\n";
  }
  struct sched_param sp {};
  sp.sched_priority = priority;
  if (::sched_setscheduler(0, SCHED_FIFO, &sp) == 0) {
    s.sched_fifo = true;
  } else if (!quiet) {
    std::cerr << "fopid-ctrl: warning: SCHED_FIFO priority " << priority << " not permitted (" << std::strerror(errno)
              << "); running with the default scheduler, expect larger jitter\n";
  }
  return s;
}

template <class Law>
int run(const Options& o, const lc::CoeffFile& file, fw::AppConfig cfg, std::vector<Law>& laws,
        std::vector<Law>& derivs) {
  std::vector<fw::Design<Law>> designs;
  for (std::size_t i = 0; i < laws.size(); ++i) {
    designs.push_back(fw::Design<Law>{&laws[i], derivs.empty() ? nullptr : &derivs[i]});
  }
  lc::SocketCan bus;
  std::string err;
  if (!bus.open(o.iface, lc::controller_rx_filters(), err)) {
    std::cerr << "fopid-ctrl: " << err << "\n";
    const bool bad_arg = err.find("does not exist") != std::string::npos || err.find("interface name") != std::string::npos ||
                         err.find("is not a CAN interface") != std::string::npos;
    return bad_arg ? 2 : 1;
  }
  lc::LinuxHal hal(bus, o.mode == "realtime" ? lc::LinuxHal::Clock::monotonic : lc::LinuxHal::Clock::step);
  fw::ControlApp<Law> app(hal, cfg, designs.data(), static_cast<std::uint8_t>(designs.size()));

  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);

  lc::RunLimits lim;
  lim.period_us = cfg.period_us;
  lim.max_steps = o.max_steps;
  lim.duration_s = o.duration_s;
  lim.idle_step_ms = o.idle_step_ms;
  lc::JitterStats jitter;
  RtSetup rts;
  lc::RunResult res;
  if (o.mode == "realtime") {
    rts = setup_realtime(o.priority, o.quiet);
    res = lc::run_realtime(bus, hal, app, lim, jitter, g_stop);
  } else {
    res = lc::run_lockstep(bus, hal, app, lim, g_stop);
  }

  const fw::AppStatus& st = app.status();
  nlohmann::json j;
  j["mode"] = o.mode;
  j["coefficients"] = {{"file", file.path}, {"name", file.name}, {"realization", file.realization},
                       {"ts_s", file.ts_s}, {"designs", file.labels}};
  j["steps"] = res.steps;
  j["idle_steps"] = res.idle_steps;
  j["state"] = fw::state_name(st.state);
  j["fault_flags"] = st.fault_flags;
  j["faults_entered"] = st.faults_entered;
  j["active_design"] = st.active_design;
  j["field_cmd_pu"] = st.field_cmd_pu;
  j["counters"] = {{"bad_frames", st.bad_frames}, {"stale_frames", st.stale_frames},
                   {"missed_frames", st.missed_frames}, {"overruns", st.overruns}, {"timeouts", st.timeouts},
                   {"error_frames", st.error_frames}, {"tx_failures", st.tx_failures},
                   {"ignored_frames", st.ignored_frames}, {"loop_time_max_us", st.loop_time_max_us}};
  j["socket"] = {{"frames_received", bus.frames_received()}, {"error_frames", bus.error_frames()},
                 {"rx_dropped", hal.rx_dropped()}, {"tx_failures", bus.tx_failures()}};
  if (o.mode == "realtime") {
    j["realtime"] = {{"sched_fifo", rts.sched_fifo}, {"mlockall", rts.mlocked}};
    j["jitter_us"] = {{"count", jitter.count()}, {"min", jitter.min_us()}, {"mean", jitter.mean_us()},
                      {"p50", jitter.percentile_us(0.5)}, {"p99", jitter.percentile_us(0.99)},
                      {"max", jitter.max_us()}, {"missed_releases", jitter.missed_releases()}};
  }
  if (!o.stats.empty()) {
    if (!write_atomically(o.stats, j.dump(2) + "\n", err)) {
      std::cerr << "fopid-ctrl: " << err << "\n";
      return 1;
    }
  }
  if (!o.quiet) std::cout << j.dump(2) << "\n";
  if (res.bus_failed) {
    std::cerr << "fopid-ctrl: CAN bus failure: " << bus.last_error() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App cli{"fopid-ctrl: AVR field-voltage controller over SocketCAN (fopid-avr Linux board)"};
  cli.footer(fmt::format(fmt::runtime(kFooter), 100.0 * fopid::can::avr_bus_load(fopid::can::kDefaultBitrate_bit_s, true),
                         100.0 * fopid::can::avr_bus_load(fopid::can::kDefaultBitrate_bit_s, false)));
  cli.add_option("--can", o.iface, "SocketCAN interface, e.g. vcan0")->required();
  cli.add_option("--coeffs", o.coeffs, "coefficient JSON written by `fopid-tune emit` (float32 or q31)")->required();
  cli.add_option("--mode", o.mode, "lockstep (one step per measurement frame) or realtime")
      ->required()->check(CLI::IsMember({"lockstep", "realtime"}));
  cli.add_option("--design", o.design, "initial design index in the file")->check(CLI::Range(0, 15));
  cli.add_option("--timeout-periods", o.timeout_periods, "periods without a valid measurement before FAULT")
      ->check(CLI::Range(1, 255));
  cli.add_option("--recovery", o.recovery, "automatic recovery after N valid measurements; 0 = enable toggle only")
      ->check(CLI::Range(0, 65535));
  cli.add_option("--max-delta", o.max_delta, "largest accepted E2E counter step (1 = no frame loss tolerated)")
      ->check(CLI::Range(1, 15));
  cli.add_option("--safe", o.safe, "field command outside RUN: hold (last value) or ramp (to --safe-level)")
      ->check(CLI::IsMember({"hold", "ramp"}));
  cli.add_option("--safe-level", o.safe_level, "safe field command, pu");
  cli.add_option("--safe-ramp", o.safe_ramp, "ramp rate to the safe level, pu/s");
  auto* fmin = cli.add_option("--field-min", o.field_min, "field command lower limit, pu (default: design saturation)");
  auto* fmax = cli.add_option("--field-max", o.field_max, "field command upper limit, pu (default: design saturation)");
  cli.add_option("--setpoint", o.setpoint, "initial voltage set-point, pu");
  cli.add_option("--setpoint-rate", o.setpoint_rate, "set-point rate limit, pu/s");
  cli.add_flag("--enable", o.enable, "start enabled (otherwise wait for AVR_SetPoint with enable = 1)");
  cli.add_option("--derivative", o.derivative, "derivative acts on the error or on the measurement (no set-point kick)")
      ->check(CLI::IsMember({"error", "measurement"}));
  cli.add_option("--max-steps", o.max_steps, "stop after N steps (0: run until SIGINT/SIGTERM)");
  cli.add_option("--duration-s", o.duration_s, "stop after this much step time, s (0: no limit)")
      ->check(CLI::Range(0.0, 1e9));
  cli.add_option("--idle-step-ms", o.idle_step_ms, "lockstep: step anyway after this much silence, ms (0: never)")
      ->check(CLI::Range(0, 60000));
  cli.add_option("--overrun-budget-us", o.overrun_budget_us,
                 "realtime: loop time above this is an overrun fault (default: one period)")
      ->check(CLI::Range(0L, 10000000L));
  cli.add_option("--priority", o.priority, "SCHED_FIFO priority in realtime mode")->check(CLI::Range(1, 99));
  cli.add_option("--stats", o.stats, "write the run summary as JSON to this file (atomically)");
  cli.add_flag("--quiet", o.quiet, "no summary on stdout, no warnings");
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) {
      std::cout << cli.help();
      return 0;
    }
    std::cerr << "fopid-ctrl: " << e.what() << "\nRun 'fopid-ctrl --help' for the options.\n";
    return 2;
  }
  if (o.mode == "lockstep" && o.overrun_budget_us >= 0) {
    std::cerr << "fopid-ctrl: --overrun-budget-us applies to --mode realtime only (a lockstep step has no wall clock)\n";
    return 2;
  }
  o.field_min_set = fmin->count() > 0;
  o.field_max_set = fmax->count() > 0;

  lc::CoeffFile file;
  try {
    file = lc::load_coeff_file(o.coeffs);
  } catch (const lc::CoeffError& e) {
    std::cerr << "fopid-ctrl: " << e.what() << "\n";
    return 2;
  }
  const std::size_t n_designs = file.labels.size();
  if (static_cast<std::size_t>(o.design) >= n_designs) {
    std::cerr << "fopid-ctrl: --design " << o.design << ": the file holds " << n_designs << " design(s)\n";
    return 2;
  }
  const double period = static_cast<double>(file.ts_s) * 1e6;
  const auto period_us = static_cast<long>(period + 0.5);
  if (period_us < 50 || period_us > 1000000 || std::fabs(period - static_cast<double>(period_us)) > 1e-3 * period) {
    std::cerr << "fopid-ctrl: " << o.coeffs << ": ts_s = " << file.ts_s
              << " s is not a whole number of microseconds in [50 us, 1 s]\n";
    return 2;
  }

  const auto& vf = fopid::can::avr::kFieldCommandSignals[3];
  fw::AppConfig cfg;
  cfg.period_us = static_cast<std::uint32_t>(period_us);
  cfg.timeout_periods = static_cast<std::uint8_t>(o.timeout_periods);
  cfg.recovery_valid_measurements = static_cast<std::uint16_t>(o.recovery);
  cfg.max_delta_counter = static_cast<std::uint8_t>(o.max_delta);
  cfg.safe_action = o.safe == "hold" ? fw::SafeAction::hold : fw::SafeAction::ramp;
  cfg.safe_field_pu = o.safe_level;
  cfg.safe_ramp_pu_per_s = o.safe_ramp;
  const auto d0 = static_cast<std::size_t>(o.design);
  cfg.field_min_pu = o.field_min_set ? o.field_min : std::max(vf.min, file.out_min_pu[d0]);
  cfg.field_max_pu = o.field_max_set ? o.field_max : std::min(vf.max, file.out_max_pu[d0]);
  cfg.setpoint_rate_pu_per_s = o.setpoint_rate;
  cfg.initial_setpoint_pu = o.setpoint;
  cfg.enabled_at_start = o.enable;
  cfg.initial_design = static_cast<std::uint8_t>(o.design);
  cfg.derivative_on = o.derivative == "measurement" ? fw::DerivativeOn::measurement : fw::DerivativeOn::error;
  cfg.overrun_budget_us = o.mode == "lockstep"        ? 0u
                          : o.overrun_budget_us >= 0 ? static_cast<std::uint32_t>(o.overrun_budget_us)
                                                     : cfg.period_us;
  if (const char* bad = fw::first_invalid_field(cfg)) {
    std::cerr << "fopid-ctrl: invalid configuration: " << option_of(bad) << " (" << bad << ")\n";
    return 2;
  }

  if (file.realization == "float32") {
    using C = rt::Controller<rt::Float32>;
    std::vector<rt::Design<rt::Float32>> d_only;
    std::vector<rt::Design<rt::Float32>> pi_only;
    d_only.reserve(n_designs);
    pi_only.reserve(n_designs);
    std::vector<C> laws;
    std::vector<C> derivs;
    laws.reserve(n_designs);
    derivs.reserve(n_designs);
    for (std::size_t i = 0; i < n_designs; ++i) {
      if (cfg.derivative_on == fw::DerivativeOn::measurement) {
        pi_only.push_back(lc::without_derivative(file.f32[i]));
        laws.emplace_back(pi_only.back());
        d_only.push_back(lc::derivative_only(file.f32[i]));
        derivs.emplace_back(d_only.back());
      } else {
        laws.emplace_back(file.f32[i]);
      }
    }
    return run<C>(o, file, cfg, laws, derivs);
  }
  using Q = rt::Controller<rt::Q31>;
  using L = fw::Q31Law<Q>;
  std::vector<rt::Design<rt::Q31>> d_only;
  std::vector<rt::Design<rt::Q31>> pi_only;
  d_only.reserve(n_designs);
  pi_only.reserve(n_designs);
  std::vector<Q> qlaws;
  std::vector<Q> qderivs;
  qlaws.reserve(n_designs);
  qderivs.reserve(n_designs);
  std::vector<L> laws;
  std::vector<L> derivs;
  for (std::size_t i = 0; i < n_designs; ++i) {
    if (cfg.derivative_on == fw::DerivativeOn::measurement) {
      pi_only.push_back(lc::without_derivative(file.q31[i]));
      qlaws.emplace_back(pi_only.back());
    } else {
      qlaws.emplace_back(file.q31[i]);
    }
    laws.emplace_back(qlaws.back(), file.error_full_scale, file.command_full_scale);
    if (cfg.derivative_on == fw::DerivativeOn::measurement) {
      d_only.push_back(lc::derivative_only(file.q31[i]));
      qderivs.emplace_back(d_only.back());
      derivs.emplace_back(qderivs.back(), file.error_full_scale, file.command_full_scale);
    }
  }
  return run<L>(o, file, cfg, laws, derivs);
}
