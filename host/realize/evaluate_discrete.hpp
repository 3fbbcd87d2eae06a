#pragma once
// `evaluate --approx discrete`: the loop as deployed, callable like design::evaluate() so that the
// tuner can optimise it (tune --approx discrete).
//
// Pipeline: gains -> design core's Oustaloup model (FOMCON split) -> realisable continuous
// controller (roll-off) -> discretisation at Ts -> coefficient quantisation (float32/Q31/float64)
// -> effective transfer function of the stored coefficients -> sampled loop with ZOH and
// `delay_samples` of computation delay. Margins and Ms from the frequency response of that loop
// (sampled_loop.hpp, 0 < w < pi/Ts); stability from the eigenvalues of the exact discrete closed
// loop; step metrics from its sampled step response over `step_horizon_s`; noise gain as in
// noise_gain.hpp. The tuner evaluates the same quantities faster with DeployedEvaluator.
#include <vector>

#include "host/design/evaluate.hpp"
#include "host/realize/accuracy.hpp"
#include "host/realize/discrete_options.hpp"
#include "host/realize/discretize.hpp"
#include "host/realize/noise_gain.hpp"
#include "host/realize/quantize.hpp"

namespace fopid::realize {

struct DiscreteAccuracy {
  Deviation realised_vs_float64;          // over [wb, pi/(2 Ts)]
  Deviation float64_vs_continuous_low;    // over [wb, 0.01 pi/Ts]
  std::vector<Deviation> float64_vs_continuous_per_decade;  // (0.01 pi/Ts, pi/(2 Ts)]
  Deviation rolloff_vs_ideal_low;         // realisable continuous vs the design core's model
};

struct DiscreteEvaluation {
  design::EvalReport report;  // margins of the sampled loop, stability of the discrete loop
  double spectral_radius = 0.0;
  NoiseGain noise_gain;
  ContinuousController continuous;
  DiscreteController float64_design;
  QuantizedDesign quantized;
  DiscreteController realised;
  DiscreteAccuracy accuracy;
};

// Throws design::InputError for bad options (Ts <= 0, band edge at or beyond Nyquist, ...).
DiscreteEvaluation evaluate_discrete(const design::FopidGains& gains, const design::AvrPlantParams& plant,
                                     const design::EvalOptions& options, const DiscreteOptions& discrete);

}  // namespace fopid::realize
