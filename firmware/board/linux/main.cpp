// fopid-ctrl: the AVR controller on Linux over SocketCAN. Loads a coefficient file written by
// `fopid-tune emit`, runs fopid::fw::ControlApp with the runtime controller, in lockstep (SIL)
// or real-time mode. Bad arguments or files: message on stderr, nothing on stdout, exit code 2.
#include <sched.h>
#include <sys/mman.h>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "common/hosted/guarded_main.hpp"
#include "common/can/bus_load.hpp"
#include "common/hosted/atomic_file.hpp"
#include "common/hosted/command_line.hpp"
#include "common/hosted/ready_file.hpp"
#include "common/hosted/coeff_file.hpp"
#include "common/hosted/deployment_profile.hpp"
#include "common/hosted/socketcan.hpp"
#include "firmware/app/app_flags.hpp"
#include "firmware/app/app_options.hpp"
#include "firmware/app/control_app.hpp"
#include "firmware/app/law_set.hpp"
#include "firmware/board/linux/ctrl_help.hpp"
#include "firmware/board/linux/jitter_stats.hpp"
#include "firmware/board/linux/linux_hal.hpp"
#include "firmware/board/linux/runner.hpp"
#include "firmware/board/linux/rx_filters.hpp"

namespace {

namespace lc = fopid::board::linux_can;
namespace fw = fopid::fw;
namespace hosted = fopid::hosted;
namespace rt = fopid::runtime;

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

// The flags of the Linux board; the application's own are fw::AppOptions (firmware/app/app_flags.hpp).
struct Options {
  std::string iface;
  std::string coeffs;
  std::string profile;
  std::string mode;
  std::uint64_t max_steps = 0;
  double duration_s = 0.0;
  int idle_step_ms = 100;
  int priority = 80;
  std::string stats;
  std::string ready;
  bool quiet = false;
  bool check = false;
  fw::AppOptions app;
};

void add_flags(CLI::App& cli, Options& o) {
  cli.footer(fmt::format(fmt::runtime(lc::kCtrlHelpFooter),
                         100.0 * fopid::can::avr_bus_load(fopid::can::kDefaultBitrate_bit_s, true),
                         100.0 * fopid::can::avr_bus_load(fopid::can::kDefaultBitrate_bit_s, false)));
  cli.add_option("--can", o.iface, "SocketCAN interface, e.g. vcan0")->required();
  cli.add_option("--coeffs", o.coeffs, "coefficient JSON written by `fopid-tune emit` (float32 or q31)")->required();
  cli.add_option("--mode", o.mode, "lockstep (one step per measurement frame) or realtime")
      ->required()->check(CLI::IsMember({"lockstep", "realtime"}));
  cli.add_option("--profile", o.profile,
                 "deployment profile (as for fopid-tune): the coefficient file must have been emitted under it (Ts, "
                 "realisation, command limits, full scales are compared), and its derivative placement applies "
                 "unless --derivative is given");
  fw::add_app_flags(cli, o.app);
  cli.add_option("--max-steps", o.max_steps, "stop after N steps (0: run until SIGINT/SIGTERM)");
  cli.add_option("--duration-s", o.duration_s, "stop after this much step time, s (0: no limit)")
      ->check(CLI::Range(0.0, 1e9));
  cli.add_option("--idle-step-ms", o.idle_step_ms, "lockstep: step anyway after this much silence, ms (0: never)")
      ->check(CLI::Range(0, 60000));
  cli.add_option("--priority", o.priority, "SCHED_FIFO priority in realtime mode")->check(CLI::Range(1, 99));
  cli.add_option("--stats", o.stats, "write the run summary as JSON to this file (atomically)");
  cli.add_option("--ready", o.ready,
                 "create this (empty) file once the socket listens, so a script can start the plant after it");
  cli.add_flag("--quiet", o.quiet, "no summary on stdout, no warnings");
  cli.add_flag("--check", o.check,
               "check the arguments and the coefficient file, then exit (0: it would run, 2: it would refuse)");
}

// Flags that contradict each other, found before any file is read; throws hosted::InputError.
void check_flags(const Options& o) {
  if (!o.app.realtime && o.app.overrun_budget_us >= 0) {
    throw hosted::InputError("--overrun-budget-us",
                             "--overrun-budget-us applies to --mode realtime only (a lockstep step has no wall clock)");
  }
}

// The coefficient file against the profile it should have been emitted under; throws
// hosted::InputError naming --profile and the first field that differs.
void check_against_profile(const Options& o, const hosted::CoeffFile& file, const hosted::DeploymentProfile& p) {
  const auto differs = [&](const char* what, double in_profile, float in_file) {
    throw hosted::InputError("--profile", fmt::format("--profile {}: {} was not emitted under this profile: {} is {} in "
                                                      "the profile and {} in the coefficient file",
                                                      o.profile, o.coeffs, what, in_profile, in_file));
  };
  if (file.realization != p.realization) {
    throw hosted::InputError("--profile", fmt::format("--profile {}: {} was not emitted under this profile: realization "
                                                      "is {} in the profile and {} in the coefficient file",
                                                      o.profile, o.coeffs, p.realization, file.realization));
  }
  // The file stores float32 values of the profile's doubles.
  if (static_cast<float>(p.ts_s) != file.ts_s) differs("ts_s", p.ts_s, file.ts_s);
  if (file.realization == "q31") {
    if (static_cast<float>(p.error_full_scale_pu) != file.error_full_scale) {
      differs("error_full_scale_pu", p.error_full_scale_pu, file.error_full_scale);
    }
    if (static_cast<float>(p.command_full_scale_pu) != file.command_full_scale) {
      differs("command_full_scale_pu", p.command_full_scale_pu, file.command_full_scale);
    }
  }
  for (std::size_t i = 0; i < file.out_min_pu.size(); ++i) {
    if (static_cast<float>(p.limit_min_pu) != file.out_min_pu[i]) differs("limits_pu[0]", p.limit_min_pu, file.out_min_pu[i]);
    if (static_cast<float>(p.limit_max_pu) != file.out_max_pu[i]) differs("limits_pu[1]", p.limit_max_pu, file.out_max_pu[i]);
  }
}

// The application's configuration from the flags and the file; throws hosted::InputError whose
// field is a flag name (the CLI's own vocabulary) or a field of the coefficient file.
fw::AppConfig configure(const Options& o, const hosted::CoeffFile& file) {
  const std::size_t n_designs = file.labels.size();
  if (static_cast<std::size_t>(o.app.design) >= n_designs) {
    throw hosted::InputError("--design", fmt::format("--design {}: the file holds {} design(s)", o.app.design, n_designs));
  }
  const std::uint32_t period_us = fw::period_us_of(file.ts_s);
  if (period_us == 0) {
    throw hosted::InputError("ts_s", fmt::format("{}: ts_s = {} s is not a whole number of microseconds in [50 us, 1 s]",
                                                 o.coeffs, file.ts_s));
  }
  const auto d0 = static_cast<std::size_t>(o.app.design);
  const fw::AppConfig cfg = fw::make_app_config(o.app, period_us, file.out_min_pu[d0], file.out_max_pu[d0]);
  if (const char* bad = fw::first_invalid_field(cfg)) {
    throw hosted::InputError(fw::app_flag_of(bad), fmt::format("invalid configuration: {} ({})", fw::app_flag_of(bad), bad));
  }
  return cfg;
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

nlohmann::json summary(const Options& o, const hosted::CoeffFile& file, const lc::RunResult& res,
                       const fw::AppStatus& st, const hosted::SocketCan& bus, const lc::LinuxHal& hal,
                       const RtSetup& rts, const lc::JitterStats& jitter) {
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
  if (o.app.realtime) {
    j["realtime"] = {{"sched_fifo", rts.sched_fifo}, {"mlockall", rts.mlocked}};
    j["jitter_us"] = {{"count", jitter.count()}, {"min", jitter.min_us()}, {"mean", jitter.mean_us()},
                      {"p50", jitter.percentile_us(0.5)}, {"p99", jitter.percentile_us(0.99)},
                      {"max", jitter.max_us()}, {"missed_releases", jitter.missed_releases()}};
  }
  return j;
}

template <class R>
int run(const Options& o, const hosted::CoeffFile& file, const fw::AppConfig& cfg,
        const std::vector<rt::Design<R>>& designs) {
  hosted::SocketCan bus;
  try {
    bus.open(o.iface, hosted::OpenOptions{.filters = lc::controller_rx_filters(), .timestamps = false, .blocking_send = false});
  } catch (const hosted::SocketError& e) {
    std::cerr << "fopid-ctrl: " << e.what() << "\n";
    return e.names_a_bad_interface() ? 2 : 1;
  }
  const auto laws = std::make_unique<fw::LawSet<R>>(designs.data(), static_cast<std::uint8_t>(designs.size()),
                                                    cfg.derivative_on, file.error_full_scale, file.command_full_scale);
  lc::LinuxHal hal(bus, o.app.realtime ? lc::LinuxHal::Clock::monotonic : lc::LinuxHal::Clock::step);
  fw::ControlApp<typename fw::LawSet<R>::Law> app(hal, cfg, laws->designs(), laws->count());
  std::string ready_error;
  if (!o.ready.empty() && !hosted::create_ready_file(o.ready, ready_error)) {
    std::cerr << "fopid-ctrl: " << ready_error << "\n";
    return 1;
  }

  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);

  const lc::RunLimits lim{.period_us = cfg.period_us, .max_steps = o.max_steps, .duration_s = o.duration_s,
                          .idle_step_ms = o.idle_step_ms};
  lc::JitterStats jitter;
  RtSetup rts;
  lc::RunResult res;
  if (o.app.realtime) {
    rts = setup_realtime(o.priority, o.quiet);
    res = lc::run_realtime(bus, hal, app, lim, jitter, g_stop);
  } else {
    res = lc::run_lockstep(bus, hal, app, lim, g_stop);
  }
  const nlohmann::json j = summary(o, file, res, app.status(), bus, hal, rts, jitter);
  std::string err;
  if (!o.stats.empty() && !hosted::write_file_atomically(o.stats, j.dump(2) + "\n", err)) {
    std::cerr << "fopid-ctrl: " << err << "\n";
    return 1;
  }
  if (!o.quiet) std::cout << j.dump(2) << "\n";
  if (res.bus_failed) {
    std::cerr << "fopid-ctrl: CAN bus failure: " << bus.last_error() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

static int program_main(int argc, char** argv) {
  Options o;
  CLI::App cli{"fopid-ctrl: AVR field-voltage controller over SocketCAN (fopid-avr Linux board)"};
  add_flags(cli, o);
  if (const auto code = hosted::parse_command_line(cli, argc, argv, "fopid-ctrl")) return *code;
  o.app.realtime = o.mode == "realtime";
  try {
    check_flags(o);
    const hosted::CoeffFile file = hosted::load_coeff_file(o.coeffs);
    if (!o.profile.empty()) {
      const hosted::DeploymentProfile profile = hosted::read_profile_file(o.profile);
      check_against_profile(o, file, profile);
      if (cli.count("--derivative") == 0) {
        o.app.derivative_on = profile.derivative == "measurement" ? fw::DerivativeOn::measurement : fw::DerivativeOn::error;
      }
    }
    const fw::AppConfig cfg = configure(o, file);
    if (o.check) return 0;
    return file.realization == "float32" ? run<rt::Float32>(o, file, cfg, file.f32) : run<rt::Q31>(o, file, cfg, file.q31);
  } catch (const hosted::InputError& e) {
    std::cerr << "fopid-ctrl: " << e.what() << "\n";
    return 2;
  }
}

int main(int argc, char** argv) {
  return fopid::hosted::guarded_main("fopid-ctrl", [&] { return program_main(argc, argv); });
}
