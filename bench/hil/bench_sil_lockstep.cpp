// Wall time of hil/scenarios/bench_b1_10s.json (10 s of simulated time at 1 kHz, lockstep) run by
// fopid-hil-run, sandbox start-up (guest boot, CAN modules, vcan0) included: through the default
// backend (auto: UML where it boots) and through the QEMU guest. Goal: <= 6 s through QEMU/TCG.
// Counters: boot_to_vcan_s (sandbox start to vcan up) and scenario_s (guest script time).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace {

// backend= and qemu_accel= of timing.env: which guest ran it.
std::string backend(const std::string& path) {
  std::ifstream in(path);
  std::string line, name, accel;
  while (std::getline(in, line)) {
    if (line.rfind("backend=", 0) == 0) name = line.substr(8);
    if (line.rfind("qemu_accel=", 0) == 0) accel = line.substr(11);
  }
  return accel.empty() ? name : name + " (" + accel + ")";
}

std::map<std::string, double> timing(const std::string& path) {
  std::map<std::string, double> t;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    const auto eq = line.find('=');
    if (eq != std::string::npos && line.rfind("t_", 0) == 0) t[line.substr(0, eq)] = std::stod(line.substr(eq + 1));
  }
  return t;
}

void run_bench(benchmark::State& state, const char* extra_args) {
  const std::string bin = std::string(FOPID_BINARY_DIR) + "/bin";
  const std::string work = std::string(FOPID_BINARY_DIR) + "/bench-results/hil";
  const std::string coeffs = work + "/coeffs";
  if (std::system(("'" + bin + "/fopid_test_emit_coeffs' '" + coeffs + "'").c_str()) != 0) {
    state.SkipWithError("cannot write the coefficient files");
    return;
  }
  const std::string cmd = "'" + bin + "/fopid-hil-run' --no-plot " + extra_args + " --out '" + work + "/run' --coeffs-dir '" + coeffs +
                          "' '" + FOPID_SOURCE_DIR + "/hil/scenarios/bench_b1_10s.json' >/dev/null";
  double boot = 0.0, scenario = 0.0;
  for (auto _ : state) {
    if (std::system(cmd.c_str()) != 0) {
      state.SkipWithError("fopid-hil-run failed");
      return;
    }
    auto t = timing(work + "/run/sandbox/timing.env");
    boot += t["t_vcan_up"] - t["t_start"];
    scenario += t["t_script_end"] - t["t_vcan_up"];
  }
  state.SetLabel("backend " + backend(work + "/run/sandbox/timing.env"));
  const auto n = static_cast<double>(state.iterations());
  state.counters["boot_to_vcan_s"] = boot / n;
  state.counters["scenario_s"] = scenario / n;
}

// As the SIL suite and the demo run: fopid-bus-record logs the whole bus (bus.log) in batches,
// beside the plant's frames.log.
void BM_SilLockstep10s(benchmark::State& state) { run_bench(state, ""); }
// Plant and controller only (fopid-hil-run --bus-log none).
void BM_SilLockstep10sNoBusLog(benchmark::State& state) { run_bench(state, "--bus-log none"); }
// The whole bus logged by can-utils' candump -L, which reads frame by frame.
void BM_SilLockstep10sCandump(benchmark::State& state) { run_bench(state, "--bus-log candump"); }

// The same as BM_SilLockstep10s through the QEMU guest (KVM where it is real, else TCG). A TCG
// guest's speed on a shared 2-core machine swings by up to 1.5x from one run to the next, so
// this one runs 5 times and the report gives min / median / max.
void BM_SilLockstep10sQemu(benchmark::State& state) { run_bench(state, "--sandbox qemu"); }

BENCHMARK(BM_SilLockstep10s)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_SilLockstep10sNoBusLog)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_SilLockstep10sCandump)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_SilLockstep10sQemu)->Unit(benchmark::kSecond)->Iterations(1)->Repetitions(5)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
