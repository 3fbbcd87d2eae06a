#pragma once
// Everything a `fopid-tune tune` run depends on.  Defaults are the paper's setting (Pan & Das 2013):
// FOPID, Henon source, gamultiobj operators, 200 x 150, elite 30, Pareto fraction 0.35,
// Kp, Ki, Kd in [0, 10], lambda, mu in [0, 2], exact fractional operators, the paper's plant.
// The crossover fraction default is MATLAB's 0.8; the paper sweeps it (see `fopid-tune study`).
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/hosted/deployment_profile.hpp"
#include "host/design/controller.hpp"
#include "host/design/evaluate.hpp"
#include "host/design/plant.hpp"
#include "host/optim/front_refinement.hpp"
#include "host/optim/nsga2.hpp"
#include "host/tune/avr_problem.hpp"
#include "host/tune/objective_set.hpp"

namespace fopid::tune {

// The decision variables in their order (a PID uses the first three, the gains).
inline constexpr std::array<const char*, 5> kVariableNames = {"kp", "ki", "kd", "lambda", "mu"};
inline constexpr std::size_t kGainCount = 3;

struct TuneConfig {
  design::ControllerKind controller = design::ControllerKind::fopid;
  std::string rng = "henon";
  std::uint64_t seed = 0;
  optim::Nsga2Options nsga2 = paper_nsga2_options();
  std::vector<double> lower;  // empty: default_lower(controller)
  std::vector<double> upper;
  design::AvrPlantParams plant;
  std::string plant_file;  // recorded in run.json; empty = the paper's plant
  design::EvalOptions eval;
  PracticalConstraints constraints;
  // wgc and PM, or also the deployed controller's noise gain (needs `discrete`).
  ObjectiveSet objectives = ObjectiveSet::wgc_pm;
  // tune --approx discrete: optimise the sampled loop as deployed (eval.approx gives the Oustaloup
  // order and band of the realised controller).
  std::optional<realize::DiscreteOptions> discrete;
  // The deployment profile of the run, recorded in run.json and pareto.csv so that `emit --from`
  // can tell whether a front's margins are those of the controller it will realise.
  hosted::DeploymentProfile profile;
  std::size_t threads = 1;
  // Size of the external archive that pareto.csv and the per-generation hypervolume come from
  // (optim/archive.hpp); 0: the final population's feasible first front instead.
  std::size_t archive_size = 0;
  // Independent NSGA-II runs in sequence (one random stream), all feeding the archive: the union
  // of short runs varies less from seed to seed than one long run.
  std::size_t restarts = 1;
  // The operator set of restart k is restart_operators[k % size] (empty: nsga2.operators for all).
  // Intermediate crossover with shrinking Gaussian mutation (gamultiobj) finds the ends of the
  // exact FOPID front, SBX with polynomial mutation (canonical) converges its middle and the
  // deployed front's: one archive fed by both keeps what each finds.
  std::vector<optim::OperatorSet> restart_operators;
  // Rounds of local refinement of the archive after the NSGA-II generations (optim/front_refinement.hpp);
  // needs the archive.
  optim::FrontRefinementOptions refinement;

  static optim::Nsga2Options paper_nsga2_options();
};

std::vector<double> default_lower(design::ControllerKind kind);
std::vector<double> default_upper(design::ControllerKind kind);
// The runtime realises one integrator and one differentiator: lambda in [0, 1], mu in [0, 2).
// mu stops just short of 2 (s * s^0.999), the largest derivative order the runtime can realise.
std::vector<double> default_upper_discrete(design::ControllerKind kind);

// Fills empty bounds with the defaults; throws hosted::InputError naming the offending field
// (population, bounds, rng, ts_s, ...) when the configuration is not usable. It calls the options'
// own checks (optim::validate, realize::validate, design::validate) rather than repeating them.
void finalise_config(TuneConfig& config);

const char* controller_name(design::ControllerKind kind);

}  // namespace fopid::tune
