// fopid-hil-study: the robustness study's table and plots from finished SIL runs.
//
//   fopid-hil-study --runs DIR --out DIR [--no-plot] SCENARIO.json...
//
// Reads DIR/<scenario>/metrics.json of each scenario (as written by fopid-hil-run --out DIR) and
// writes robustness.md, robustness.csv, robustness.json and robustness_<design>.png (terminal
// voltage overlay per design). The design label is the coefficient file's name (d1.json -> D1),
// the gain the scenario's plant.loop_gain_multiplier.
// Exit: 0 written, 1 a run's outputs are missing or unreadable, 2 bad input.
#include <CLI/CLI.hpp>

#include <cstdio>

#include "common/hosted/guarded_main.hpp"
#include "common/hosted/command_line.hpp"
#include "hil/runner/robustness_study.hpp"
#include "hil/runner/scenario.hpp"

static int program_main(int argc, char** argv) {
  CLI::App app{"fopid-hil-study: robustness table and plots from SIL runs"};
  std::string runs, out;
  std::vector<std::string> paths;
  bool no_plot = false;
  app.add_option("--runs", runs, "results directory of fopid-hil-run")->required();
  app.add_option("--out", out, "where the table and plots go")->required();
  app.add_flag("--no-plot", no_plot, "skip the gnuplot overlays");
  app.add_option("scenarios", paths, "the study's scenario JSON files")->required();
  if (const auto code = fopid::hosted::parse_command_line(app, argc, argv, "fopid-hil-study")) return *code;
  std::vector<fopid::hil::Scenario> scenarios;
  std::string error;
  if (!fopid::hil::load_scenarios(paths, scenarios, error)) {
    std::fprintf(stderr, "fopid-hil-study: %s\n", error.c_str());
    return 2;
  }
  std::vector<fopid::hil::StudyRow> rows;
  if (!fopid::hil::read_study_rows(scenarios, runs, rows, error) ||
      !fopid::hil::write_study(rows, runs, out, !no_plot, error)) {
    std::fprintf(stderr, "fopid-hil-study: %s\n", error.c_str());
    return 1;
  }
  std::fputs(fopid::hil::study_markdown(rows).c_str(), stdout);
  return 0;
}

int main(int argc, char** argv) {
  return fopid::hosted::guarded_main("fopid-hil-study", [&] { return program_main(argc, argv); });
}
