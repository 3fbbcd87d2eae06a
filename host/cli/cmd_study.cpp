// fopid-tune study: repeated tuning runs per random source (and crossover fraction), final
// hypervolume per run, median/IQR per arm, pairwise Mann-Whitney U, box plot.
// Writes study.csv, study.json, study_box.dat, study_box.gp, study_box.png into --out DIR.
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "common/hosted/atomic_file.hpp"
#include "host/cli/commands.hpp"
#include "host/cli/output_dir.hpp"
#include "host/cli/gnuplot_render.hpp"
#include "host/cli/output_format.hpp"
#include "host/cli/tune_options.hpp"
#include "host/cli/usage_error.hpp"
#include "host/optim/make_random_source.hpp"
#include "host/tune/study.hpp"

namespace fopid::cli {

namespace {

struct StudyArgs {
  TuneArgs tune;
  std::size_t seeds = 30;
};

std::vector<std::string> split_names(const std::string& text) {
  std::vector<std::string> out;
  for (const auto& f : split_csv_line(text)) out.push_back(f);
  return out;
}

void run(const StudyArgs& a) {
  const auto rngs = split_names(a.tune.rng);
  const auto& known = optim::random_source_names();
  if (rngs.empty()) throw UsageError("--rng: no source given");
  for (const auto& r : rngs) {
    if (std::find(known.begin(), known.end(), r) == known.end()) {
      throw UsageError(fmt::format("--rng: unknown source '{}' (henon, logistic, prng)", r));
    }
  }
  const auto crs = parse_number_list(a.tune.cr, "--cr");
  if (crs.empty()) throw UsageError("--cr: no value given");
  tune::TuneConfig base;
  for (double cr : crs) base = config_from_args(a.tune, rngs.front(), cr);  // validates every Cr
  check_output_dir(a.tune.out);

  const bool show = !a.tune.quiet && ::isatty(2) == 1;
  const auto r = tune::run_study(base, rngs, crs, a.seeds, [&](std::size_t done, std::size_t total) {
    if (show) std::fprintf(stderr, "\rrun %zu/%zu   ", done, total);
  });
  if (show) std::fputs("\n", stderr);

  namespace fs = std::filesystem;
  const fs::path dir = make_output_dir(a.tune.out);
  const auto j = tune::study_json(base, r);
  hosted::OutputSet outputs;
  outputs.add(dir / "study.csv", tune::study_csv(r));
  outputs.add(dir / "study.json", j.dump(2) + "\n");
  outputs.add(dir / "study_box.dat", tune::study_box_data(r));
  outputs.commit();
  render_gnuplot(dir, "study_box.gp", tune::study_box_script(r, "study_box.dat", "study_box.png"),
                 "study_box.png");
  if (!a.tune.quiet) {
    for (const auto& arm : j["arms"]) {
      std::fprintf(stderr, "%-22s median %.6g  IQR %.6g\n", arm["label"].get<std::string>().c_str(),
                   arm["median"].get<double>(), arm["iqr"].get<double>());
    }
  }
}

}  // namespace

void register_study(CLI::App* cmd) {
  const auto args = std::make_shared<StudyArgs>();
  add_tune_options(*cmd, args->tune, true);
  cmd->add_option("--seeds", args->seeds, "runs per arm (seeds 1..S)")->capture_default_str();
  cmd->callback([args] { run(*args); });
}

}  // namespace fopid::cli
