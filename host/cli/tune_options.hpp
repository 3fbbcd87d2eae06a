#pragma once
// The option set shared by `fopid-tune tune` and `fopid-tune study`: parsed into a TuneConfig,
// validated completely (including the output directory) before anything is written.
#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "host/cli/profile_options.hpp"
#include "host/tune/tune_config.hpp"

namespace fopid::cli {

struct TuneArgs {
  std::string controller = "fopid";
  std::string step_test_file;
  std::string rng = "henon";  // study: a comma-separated list
  std::string operators = "gamultiobj";
  std::size_t pop = 200;
  std::size_t gen = 150;
  std::uint64_t seed = 0;
  std::string cr = "0.8";  // study: a comma-separated list
  std::size_t elite = 30;
  double pareto_fraction = 0.35;
  std::string bounds;
  std::string approx = "exact";
  ProfileArgs profile;  // the realised controller (--approx discrete) and what the front records
  bool no_split = false;
  std::string plant_file;
  std::size_t threads = 0;  // 0: all hardware threads
  // Defaults are the paper's configuration (what `study` and `tune --preset paper` run);
  // apply_tune_preset() replaces those not given on the command line by the tuner's defaults.
  std::string preset = "default";
  std::size_t archive = 0;
  std::size_t refine = 0;
  std::size_t restarts = 1;
  bool corners = false;
  double log_init = 0.0;
  std::string log_gains = "kp,ki,kd";
  std::string refine_sigma = "0.05,0.002";
  double refine_extend = 0.0;
  double refine_ends = 0.5;
  double refine_relative = 0.0;
  double refine_repair = 0.0;
  double refine_bisect = 0.0;
  std::size_t refine_bisect_steps = 6;
  std::size_t refine_repair_edge = 0;
  double refine_gaps = 0.0;
  std::string objectives = "wgc,pm";  // tune only (the study's hypervolume is the 2-D one)
  double max_ms = 0.0, min_gm_db = 0.0, max_wgc = 0.0, max_noise_gain = 0.0;
  bool has_max_ms = false, has_min_gm_db = false, has_max_wgc = false, has_max_noise_gain = false;
  bool quiet = false;
  std::string out;
};

// Adds the shared options to `cmd`; `study` selects list-valued --rng/--cr help texts.
void add_tune_options(CLI::App& cmd, TuneArgs& args, bool study);

// `tune --preset default` (the default): Cr 0.2, 130 generations, 38 refinement rounds, corner
// start, archive of 200, for every one of those options not given explicitly; `--preset paper`
// keeps the paper's values (Cr 0.8, 150 generations, final population's front).
void apply_tune_preset(const CLI::App& cmd, TuneArgs& args);

// Builds and validates the configuration. Throws UsageError naming the option on bad input.
// For the study, rng and cr are taken from the first list items (the caller sweeps the lists).
tune::TuneConfig config_from_args(const TuneArgs& args, const std::string& rng, double cr);

}  // namespace fopid::cli
