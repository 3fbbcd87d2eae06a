// One candidate of `tune --approx discrete`: the loop as deployed (discretise, quantise, sampled-loop
// margins, noise gain, eigenvalues of the discrete closed loop), accuracy figures off, through
// evaluate_discrete() (the full report) and through DeployedEvaluator (what the tuner calls: same
// margins, noise gain and stability verdict). Compare the two in the same run.
#include <benchmark/benchmark.h>

#include "host/realize/deployed_evaluator.hpp"
#include "host/realize/evaluate_discrete.hpp"

namespace fd = fopid::design;
namespace fr = fopid::realize;

namespace {

const fd::FopidGains kB1{0.963224, 0.359946, 0.281638, 0.549116, 1.830795};
const fd::FopidGains kB2{0.077937, 0.026848, 0.40557, 1.0, 1.0};

fd::EvalOptions tuner_options() {
  fd::EvalOptions o;
  o.approx.method = fd::Approx::oustaloup;
  o.approx.wb_rad_s = 1e-2;
  o.approx.wh_rad_s = 1e3;
  o.stability = true;
  o.step = false;
  return o;
}

fr::DiscreteOptions discrete_options(fr::Realization realization) {
  fr::DiscreteOptions d;
  d.ts_s = 1e-3;
  d.realization = realization;
  d.accuracy = false;
  d.scaling = {2.0, 10.0};  // the CLI's defaults (--error-fs, --command-fs)
  d.limits = {-5.0, 5.0};
  return d;
}

void run(benchmark::State& state, const fd::FopidGains& g, fr::Realization realization) {
  const fd::EvalOptions o = tuner_options();
  const fr::DiscreteOptions d = discrete_options(realization);
  const fd::AvrPlantParams plant;
  for (auto _ : state) {
    fr::DiscreteEvaluation ev = fr::evaluate_discrete(g, plant, o, d);
    benchmark::DoNotOptimize(ev);
  }
}

void BM_EvaluateDiscreteFopidFloat32(benchmark::State& s) { run(s, kB1, fr::Realization::float32); }
void BM_EvaluateDiscreteFopidQ31(benchmark::State& s) { run(s, kB1, fr::Realization::q31); }
void BM_EvaluateDiscretePidFloat32(benchmark::State& s) { run(s, kB2, fr::Realization::float32); }

void run_deployed(benchmark::State& state, const fd::FopidGains& g, fr::Realization realization) {
  const fr::DeployedEvaluator evaluator({}, tuner_options(), discrete_options(realization));
  for (auto _ : state) {
    fr::DeployedEvaluation ev = evaluator.evaluate(g);
    benchmark::DoNotOptimize(ev);
  }
}

void BM_DeployedFopidFloat32(benchmark::State& s) { run_deployed(s, kB1, fr::Realization::float32); }
void BM_DeployedFopidQ31(benchmark::State& s) { run_deployed(s, kB1, fr::Realization::q31); }
void BM_DeployedPidFloat32(benchmark::State& s) { run_deployed(s, kB2, fr::Realization::float32); }

}  // namespace

BENCHMARK(BM_EvaluateDiscreteFopidFloat32)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EvaluateDiscreteFopidQ31)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EvaluateDiscretePidFloat32)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DeployedFopidFloat32)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DeployedFopidQ31)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DeployedPidFloat32)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
