// Optimiser speed: overhead per generation at N = 200 (NSGA-II work without the problem's cost,
// measured on a problem whose evaluation is a few flops), and a full paper-size AVR tune in exact
// mode (200 x 150, gamultiobj, henon, 2 threads).
#include <benchmark/benchmark.h>

#include <span>

#include "host/optim/nsga2.hpp"
#include "host/optim/prng_source.hpp"
#include "host/optim/box_problem.hpp"
#include "host/optim/henon_source.hpp"
#include "host/tune/tune_run.hpp"

namespace {

using namespace fopid;

// Two objectives, two variables, cost ~ 5 flops: what remains of a generation is the optimiser.
class Cheap final : public optim::BoxProblem {
 public:
  Cheap() : BoxProblem(std::vector<double>(5, 0.0), std::vector<double>(5, 1.0), 2) {}
  double evaluate(std::span<const double> x, std::span<double> f) const override {
    f[0] = x[0];
    f[1] = 1.0 - x[0] + (x[1] + x[2] + x[3] + x[4]) * 0.25;
    return 0.0;
  }
};

void BM_OverheadPerGeneration(benchmark::State& state) {
  const Cheap p;
  optim::Nsga2Options o;
  o.population = 200;
  o.generations = 100;
  o.operators = state.range(0) ? optim::OperatorSet::gamultiobj : optim::OperatorSet::canonical;
  optim::ThreadPool pool(1);
  for (auto _ : state) {
    optim::PrngSource rng(1);
    auto r = optim::run_nsga2(p, o, rng, pool);
    benchmark::DoNotOptimize(r.evaluations);
  }
  // CPU seconds per generation (shown with a time unit); the target is <= 0.15 ms at N = 200.
  state.counters["time_per_generation"] = benchmark::Counter(
      static_cast<double>(o.generations),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.SetLabel(o.operators == optim::OperatorSet::canonical ? "canonical" : "gamultiobj");
}
BENCHMARK(BM_OverheadPerGeneration)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_PaperSizeTuneExact(benchmark::State& state) {
  tune::TuneConfig c;  // the paper's setting: FOPID, henon, gamultiobj, 200 x 150, exact
  c.threads = static_cast<std::size_t>(state.range(0));
  tune::finalise_config(c);
  double hv = 0.0;
  for (auto _ : state) {
    const auto r = tune::run_tune(c);
    hv = r.hypervolume_per_generation.back();
  }
  state.counters["hypervolume"] = hv;
}
BENCHMARK(BM_PaperSizeTuneExact)->Arg(1)->Arg(2)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
