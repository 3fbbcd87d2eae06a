#include "host/cli/tune_options.hpp"

#include "common/hosted/step_criteria.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <string>
#include <thread>
#include <vector>

#include "host/cli/output_format.hpp"
#include "host/cli/usage_error.hpp"
#include "host/design/fractional.hpp"
#include "host/design/input_error.hpp"

namespace fopid::cli {

namespace {

constexpr const char* kApproxHelp =
    "fractional operators: exact = (jw)^a on the principal branch (what the paper's Table 1 "
    "describes); oustaloup = FOMCON oustafod convention, order N gives 2N+1 real zero/pole pairs on "
    "[WB, WH] with gain WH^a; refined = Xue/Chen modified Oustaloup (b = 10, d = 9). Unless "
    "--no-split only the fractional part of each exponent is approximated; discrete = the loop as "
    "deployed (Oustaloup order/band, roll-off, discretisation at --ts, quantised --realization, ZOH "
    "plant, --delay samples of computation delay): the front the flashed controller achieves";

}  // namespace

void add_tune_options(CLI::App& cmd, TuneArgs& a, bool study) {
  cmd.add_option("--controller", a.controller, "controller structure")
      ->check(CLI::IsMember({"fopid", "pid"}))
      ->capture_default_str();
  // The study sweeps lists of sources and crossover fractions; a tune run takes one of each, and
  // its --cr default depends on the preset (so none is shown).
  cmd.add_option("--rng", a.rng,
                 study ? "random sources to compare, comma-separated (henon, logistic, prng)"
                       : "random source: henon (paper; a=1.4, b=0.3, y scaled from [-0.3854, 0.3819]), "
                         "logistic (a=4, x0=0.2027) or prng (mt19937_64)")
      ->capture_default_str();
  CLI::Option* cr = cmd.add_option("--cr", a.cr,
                                   study ? "crossover fractions to sweep, comma-separated, e.g. 0,0.2,0.4,0.6,0.8,1"
                                         : "gamultiobj crossover fraction Cr (mutation fraction 1 - Cr); default "
                                           "preset 0.2, --preset paper 0.8");
  if (study) cr->capture_default_str();
  if (!study) {
    cmd.add_option("--seed", a.seed,
                   "seed: prng seeds mt19937_64; for henon/logistic 0 is the paper's start and "
                   "S >= 1 a perturbed start on the attractor after 1000 discarded steps")
        ->capture_default_str();
  }
  CLI::Option* ops = cmd.add_option(
      "--operators", a.operators,
      study ? "gamultiobj (paper: intermediate crossover, Gaussian mutation, elite count, Pareto fraction) or "
              "canonical (Deb 2002: SBX eta_c 20 p_c 0.9, polynomial mutation eta_m 20 p_m 1/n)"
            : "gamultiobj (paper: intermediate crossover, Gaussian mutation, elite count, Pareto fraction) or "
              "canonical (Deb 2002: SBX eta_c 20 p_c 0.9, polynomial mutation eta_m 20 p_m 1/n), or a "
              "comma-separated list of them: restart k (--restarts) uses the k-th, cycled");
  ops->capture_default_str();
  if (study) ops->check(CLI::IsMember({"gamultiobj", "canonical"}));
  cmd.add_option("--pop", a.pop, "population size (>= 4)")->capture_default_str();
  if (study) {
    cmd.add_option("--gen", a.gen, "generations (>= 1)")->capture_default_str();
  } else {
    cmd.add_option("--gen", a.gen, "generations (>= 1); default preset 130 (40 with --approx discrete without --step-test), --preset "
                   "paper 150");
  }
  cmd.add_option("--elite", a.elite, "gamultiobj elite count E (N - E children per generation)")
      ->capture_default_str();
  cmd.add_option("--pareto-fraction", a.pareto_fraction,
                 "gamultiobj: largest share of the population kept from the first front")
      ->capture_default_str();
  cmd.add_option("--bounds", a.bounds,
                 "search box LO,HI per variable: kp,ki,kd[,lambda,mu] (default 0..10 for gains, "
                 "0..2 for orders)");
  cmd.add_option("--approx", a.approx, kApproxHelp)
      ->check(CLI::IsMember({"exact", "oustaloup", "refined", "discrete"}))
      ->capture_default_str();
  cmd.add_flag("--no-split", a.no_split, "approximate s^alpha directly (no integer split)");
  cmd.add_option("--plant", a.plant_file, "plant JSON (default: the paper's AVR plant)");
  cmd.add_option("--threads", a.threads, "evaluation threads (default: all cores); results do not depend on it");
  cmd.add_option("--max-ms", a.max_ms, "constraint: sensitivity peak Ms of L S at most this")
      ->each([&a](const std::string&) { a.has_max_ms = true; });
  cmd.add_option("--min-gm-db", a.min_gm_db, "constraint: gain margin at least this (dB)")
      ->each([&a](const std::string&) { a.has_min_gm_db = true; });
  cmd.add_option("--max-wgc", a.max_wgc,
                 "constraint: J1 at most this (rad/s), e.g. a decade below the approximation's upper band edge")
      ->each([&a](const std::string&) { a.has_max_wgc = true; });
  cmd.add_option("--max-noise-gain", a.max_noise_gain,
                 "constraint (--approx discrete): max |C(e^jwTs)| from the gain crossover to Nyquist, "
                 "command pu per measurement pu; e.g. 1000 keeps a 1e-4 pu measurement LSB below "
                 "0.1 pu of command")
      ->each([&a](const std::string&) { a.has_max_noise_gain = true; });
  cmd.add_option("--step-test", a.step_test_file,
                 "constraint (--approx discrete): a step-test JSON (duration, step, set-point rate, sensor "
                 "noise, field limits and the criteria the deployed loop's step must meet, as a SIL "
                 "scenario's assert.metrics); every front design then meets them in fopid-tune simulate");
  add_profile_options(&cmd, a.profile);
  if (!study) {
    cmd.add_option("--preset", a.preset,
                   "default: gamultiobj with Cr 0.2 and 130 generations then 38 rounds of front refinement (with "
                   "--approx discrete and no --step-test: canonical, 40 generations, 109 rounds, --refine-ends 0.1 "
                   "--refine-repair 0.3 --refine-bisect 0.3, --log-init 0.5 --log-gains kp,ki for the FOPID), "
                   "--refine-extend 0.5, --refine-bisect-steps 12, --refine-repair-edge 8; "
                   "without --approx discrete also --refine-gaps 0.6, and "
                   "--refine-repair 0.6, --refine-relative 0.5 and --log-init 0.5 for the FOPID, --refine-bisect 0.2 "
                   "for the PID; corner start, archive of 200: at most the paper's 200 x 150 evaluations; "
                   "paper: the paper's configuration (Cr 0.8, 150 generations, no refinement, the final "
                   "population's front). Options given explicitly override either")
        ->check(CLI::IsMember({"default", "paper"}))
        ->capture_default_str();
    cmd.add_option("--archive", a.archive,
                   "front size: pareto.csv holds every feasible non-dominated candidate evaluated, thinned by "
                   "crowding distance to at most this many (the hypervolume per generation is this archive's); "
                   "0 = the final population's first front; default preset 200, --preset paper 0");
    cmd.add_flag("--corners,!--no-corners", a.corners,
                 "start from the box corners (2^n of them, at most a quarter of --pop) plus uniform draws; "
                 "on in the default preset, off in --preset paper");
    cmd.add_option("--log-init", a.log_init,
                   "share of the initial population (after the corners) whose gains (--log-gains) are drawn "
                   "log-uniformly over the top 3 decades of their range instead of uniformly; default preset 0.5 for "
                   "the FOPID without --approx discrete, and with --approx discrete and no --step-test (there kp and "
                   "ki only, --log-gains), else 0")
        ->capture_default_str();
    cmd.add_option("--log-gains", a.log_gains,
                   "the gains --log-init draws log-uniformly, a comma list of kp, ki, kd; default preset kp,ki with "
                   "--approx discrete and no --step-test")
        ->capture_default_str();
    cmd.add_option("--objectives", a.objectives,
                   "wgc,pm: maximise the gain crossover and the phase margin; wgc,pm,noise: also minimise the "
                   "deployed controller's measurement-noise gain (needs --approx discrete); pareto.csv then holds "
                   "the trade-off surface and run.json its 3-D hypervolume")
        ->capture_default_str();
    cmd.add_option("--restarts", a.restarts,
                   "independent NSGA-II runs of --pop x --gen in sequence, one random stream, one archive")
        ->capture_default_str();
    cmd.add_option("--refine", a.refine,
                   "rounds of front refinement after the generations: --pop children per round, each a Gaussian "
                   "step in one variable of an archive member (half of them from the front's two ends; with "
                   "probability 0.1 the variable is set to the bound it steps towards), offered back to the "
                   "archive; default preset 38 (109 with --approx discrete and no --step-test), --preset paper 0");
    cmd.add_option("--refine-extend", a.refine_extend,
                   "share of the refinement children of the front's ends that extrapolate beyond the end along "
                   "the front (x_end + t (x_end - x_near), t in (0, 2], x_near one of the 3 members nearest the end) "
                   "instead of stepping in one variable; default preset 0.5, --preset paper 0");
    cmd.add_option("--refine-ends", a.refine_ends,
                   "share of each refinement round's children whose parent is one of the front's ends (the member "
                   "best in each objective, in turn); default preset 0.1 with --approx discrete and no --step-test")
        ->capture_default_str();
    cmd.add_option("--refine-relative", a.refine_relative,
                   "share of the refinement's one-variable steps taken relative to the variable's value "
                   "(x exp(10 sigma N)) instead of its range; default preset 0.5 for the FOPID without --approx "
                   "discrete, else 0");
    cmd.add_option("--refine-gaps", a.refine_gaps,
                   "share of the refinement children not of an end whose parent is an edge of a gap of the front, "
                   "the gap drawn in proportion to the rectangle between its edges (two objectives)")
        ->capture_default_str();
    cmd.add_option("--refine-repair", a.refine_repair,
                   "share of each refinement round's evaluations spent on line searches from the children a "
                   "one-variable step made infeasible, along one other variable each, towards a lower violation, each "
                   "search that ends on the front continuing along the secant up to 8 times; default "
                   "preset 0.6 for the FOPID without --approx discrete, 0.3 with --approx discrete and no "
                   "--step-test, else 0")
        ->capture_default_str();
    cmd.add_option("--refine-repair-edge", a.refine_repair_edge,
                   "bisections (0 .. 52) between a repair search's first feasible point and the infeasible one "
                   "before it, so that the search ends on the constraint's edge; default preset 8")
        ->capture_default_str();
    cmd.add_option("--refine-bisect", a.refine_bisect,
                   "share of each refinement round's evaluations spent on bisections between the children a "
                   "one-variable step made infeasible and their parents, along that variable, towards the "
                   "feasible set's edge, with what the repair left of its share; default preset 0.2 for the PID "
                   "without --approx discrete, 0.3 with --approx discrete and no --step-test, else 0")
        ->capture_default_str();
    cmd.add_option("--refine-bisect-steps", a.refine_bisect_steps,
                   "probes (1 .. 52) of each bisection: it ends within 2^-N of the step from the edge; default preset 12")
        ->capture_default_str();
    cmd.add_option("--refine-sigma", a.refine_sigma,
                   "START,END: perturbation standard deviation as a fraction of each variable's range, "
                   "geometric from START (first round) to END (last)")
        ->capture_default_str();
  }
  cmd.add_flag("--quiet", a.quiet, "no progress line on stderr");
  cmd.add_option("--out", a.out, "output directory")->required();
}

void apply_tune_preset(const CLI::App& cmd, TuneArgs& a) {
  if (a.preset != "default") return;
  // The deployed front lies where kd is a few hundredths of its range; SBX keeps that spread in
  // the population where intermediate crossover collapses it onto one branch on some seeds, and
  // intermediate crossover finds the ideal FOPID front's ends where SBX does not (seed table in
  // host/tune/README.md). With a step test the feasible set is a small island that SBX did not
  // reach at all at the demo's settings, so that case keeps intermediate crossover. Its
  // refinement, repair on the noise cap and bisection at the fold, gains more per evaluation than
  // SBX's generations once these have found the front's branches, so 40 generations and 109
  // rounds (seed tables and alternatives in host/tune/README.md).
  const bool deployed = a.approx == "discrete" && a.step_test_file.empty() && cmd.count("--operators") == 0;
  if (deployed) a.operators = "canonical";
  if (cmd.count("--cr") == 0) a.cr = "0.2";
  if (cmd.count("--gen") == 0) a.gen = deployed ? 40 : 130;
  // The rounds fill the paper's budget of 200 x 150 = 30 000 evaluations: 200 + 130 x 170 +
  // 38 x 200 = 29 900 with gamultiobj (elite 30), 200 + 40 x 200 + 109 x 200 = 30 000 with SBX.
  if (cmd.count("--refine") == 0) a.refine = deployed ? 109 : 38;
  if (cmd.count("--refine-extend") == 0) a.refine_extend = 0.5;
  // The ideal FOPID front's tail (mu = 2, wgc rising with kd) is a thin feasible sheet sparsely
  // held: children from the edges of its gaps, and line searches back onto the sheet from the
  // steps that leave it and on along it, fill it (seed table in host/tune/README.md); its low end
  // lies at kd of a few hundredths, where relative steps stay fine. The ideal PID front has no
  // such sheet; one of its branches starts at a feasibility edge (kp = ki = 0, kd just giving the
  // loop a crossover) that bisection from the steps overshooting it reaches. On the deployed problem
  // gaps and relative steps did not raise the worst seed; its front runs along edges: the fold where
  // |L| just touches 0 dB (its highest phase margins, below about 6 rad/s), which bisection
  // reaches, and the noise cap (its tail, 26 to 38 rad/s, kd and mu in step), which repair searches
  // landed on the cap (--refine-repair-edge) follow. Its ends hold little of its area (PM near 0
  // at 38 rad/s, wgc near 0 at 180 deg), so it gives them a tenth of the children.
  if (cmd.count("--refine-bisect-steps") == 0) a.refine_bisect_steps = 12;
  if (cmd.count("--refine-repair-edge") == 0) a.refine_repair_edge = 8;
  if (deployed) {
    if (cmd.count("--refine-ends") == 0) a.refine_ends = 0.1;
    if (cmd.count("--refine-bisect") == 0) a.refine_bisect = 0.3;
    if (cmd.count("--refine-repair") == 0) a.refine_repair = 0.3;
    // Its front has no FOPID branch at small kd to reach (kd of 0.05 to 0.1 is within SBX's reach)
    // but runs at kp and ki near 0 from 0 to 38 rad/s: half the initial population drawn
    // log-uniform in kp and ki, kd uniform, keeps every seed of 1..60 on the front's high
    // phase-margin end; drawing kd log-uniform too did not raise the worst seed.
    if (a.controller == "fopid") {
      if (cmd.count("--log-init") == 0) a.log_init = 0.5;
      if (cmd.count("--log-gains") == 0) a.log_gains = "kp,ki";
    }
  }
  if (a.approx != "discrete") {
    if (cmd.count("--refine-gaps") == 0) a.refine_gaps = 0.6;
    if (cmd.count("--refine-repair") == 0 && a.controller == "fopid") a.refine_repair = 0.6;
    if (cmd.count("--refine-relative") == 0 && a.controller == "fopid") a.refine_relative = 0.5;
    if (cmd.count("--refine-bisect") == 0 && a.controller == "pid") a.refine_bisect = 0.2;
    // The ideal FOPID front's low-crossover end (below about 15 rad/s) lies at mu = 2 and kd of a
    // few hundredths with kp and ki near 0, a corner of the box that uniform draws leave empty:
    // seeds that did not walk there held a branch at mu < 2 instead. Half the initial
    // population drawn log-uniform in the gains starts every seed there (seed table in
    // host/tune/README.md). On the deployed and PID problems the worst seed was lower with it.
    if (cmd.count("--log-init") == 0 && a.controller == "fopid") a.log_init = 0.5;
  }
  if (cmd.count("--corners") == 0 && cmd.count("--no-corners") == 0) a.corners = true;
  if (cmd.count("--archive") == 0) a.archive = 200;
}

tune::TuneConfig config_from_args(const TuneArgs& a, const std::string& rng, double cr) {
  tune::TuneConfig c;
  c.controller = a.controller == "pid" ? design::ControllerKind::pid : design::ControllerKind::fopid;
  c.rng = rng;
  c.seed = a.seed;
  {
    std::vector<optim::OperatorSet> sets;
    for (std::size_t from = 0; from <= a.operators.size();) {
      const std::size_t comma = std::min(a.operators.find(',', from), a.operators.size());
      const std::string name = a.operators.substr(from, comma - from);
      const auto set = optim::operator_set_from_name(name);
      if (!set) throw UsageError("--operators: '" + name + "' is not gamultiobj or canonical");
      sets.push_back(*set);
      from = comma + 1;
    }
    c.nsga2.operators = sets.front();
    if (sets.size() > 1) c.restart_operators = sets;
  }
  c.nsga2.population = a.pop;
  c.nsga2.generations = a.gen;
  c.nsga2.gamultiobj.elite_count = a.elite;
  c.nsga2.gamultiobj.pareto_fraction = a.pareto_fraction;
  c.nsga2.gamultiobj.crossover_fraction = cr;
  c.archive_size = a.archive;
  c.refinement.rounds = a.refine;
  c.restarts = a.restarts;
  c.nsga2.corners = a.corners;
  c.nsga2.log_share = a.log_init;
  {
    const std::vector<std::string> gains(tune::kVariableNames.begin(), tune::kVariableNames.begin() + tune::kGainCount);
    c.nsga2.log_variables.clear();
    for (const std::string& name : split_csv_line(a.log_gains)) {
      const auto at = std::find(gains.begin(), gains.end(), name);
      if (at == gains.end()) throw UsageError("--log-gains: '" + name + "' is not kp, ki or kd");
      const auto j = static_cast<std::size_t>(at - gains.begin());
      if (std::find(c.nsga2.log_variables.begin(), c.nsga2.log_variables.end(), j) != c.nsga2.log_variables.end()) {
        throw UsageError("--log-gains: '" + name + "' is listed twice");
      }
      c.nsga2.log_variables.push_back(j);
    }
  }
  c.objectives = tune::objective_set_from_string(a.objectives);
  c.refinement.children_per_round = a.pop;
  c.refinement.extension_share = a.refine_extend;
  c.refinement.ends_share = a.refine_ends;
  c.refinement.relative_share = a.refine_relative;
  c.refinement.repair_share = a.refine_repair;
  c.refinement.gap_share = a.refine_gaps;
  c.refinement.bisect_share = a.refine_bisect;
  c.refinement.bisect_steps = a.refine_bisect_steps;
  c.refinement.repair_edge_steps = a.refine_repair_edge;
  {
    const auto sg = parse_number_list(a.refine_sigma, "--refine-sigma");
    if (sg.size() != 2) throw UsageError("--refine-sigma needs START,END");
    c.refinement.sigma_start = sg[0];
    c.refinement.sigma_end = sg[1];
  }
  if (!a.bounds.empty()) {
    const auto b = parse_number_list(a.bounds, "--bounds");
    if (b.size() % 2 != 0) throw UsageError("--bounds needs LO,HI pairs");
    for (std::size_t i = 0; i < b.size(); i += 2) {
      c.lower.push_back(b[i]);
      c.upper.push_back(b[i + 1]);
    }
  }
  const bool discrete = a.approx == "discrete";
  c.profile = resolve_profile(a.profile);
  const realize::DiscreteOptions d = realize::discrete_options_from(c.profile);
  if (discrete) c.discrete = d;
  c.eval.approx = approx_from_profile(c.profile, discrete ? design::Approx::oustaloup : design::approx_from_string(a.approx),
                                      !a.no_split);
  if (!a.plant_file.empty()) {
    c.plant = design::load_plant(a.plant_file);
    c.plant_file = a.plant_file;
  }
  const unsigned hw = std::thread::hardware_concurrency();
  c.threads = a.threads > 0 ? a.threads : (hw > 0 ? hw : 1);
  if (a.has_max_ms) c.constraints.max_ms = a.max_ms;
  if (a.has_min_gm_db) c.constraints.min_gm_db = a.min_gm_db;
  if (a.has_max_wgc) c.constraints.max_wgc_rad_s = a.max_wgc;
  if (a.has_max_noise_gain) c.constraints.max_noise_gain = a.max_noise_gain;
  if (!a.step_test_file.empty()) {
    c.constraints.step_test = hosted::read_step_test_file(a.step_test_file);
    c.constraints.derivative_on_measurement = c.profile.derivative == "measurement";
  }
  tune::finalise_config(c);
  return c;
}

}  // namespace fopid::cli
