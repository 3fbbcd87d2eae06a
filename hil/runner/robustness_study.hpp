#pragma once
// The robustness study's table: one row per SIL run of a design at a loop-gain multiplier (the
// paper's x1, 3, 5, 8, 12, 17 on the exciter gain), read from the runs' metrics.json, written as
// markdown, CSV and JSON, with one gnuplot overlay of the terminal voltage per design.
// Metrics conventions: common/hosted/step_metrics.hpp (NaN, null in JSON = not reached within the run).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hil/runner/metrics_file.hpp"
#include "hil/runner/scenario.hpp"

namespace fopid::hil {

struct StudyRow {
  std::string scenario;
  std::string design;  // label from the coefficient file name: d1.json -> D1
  double gain = 1.0;   // loop-gain multiplier
  hosted::StepMetrics step;
  double cmd_min_pu = 0.0;
  double cmd_max_pu = 0.0;
  bool passed = false;
};

// Reads runs_dir/<scenario name>/metrics.json for every scenario; rows sorted by design, then gain.
bool read_study_rows(const std::vector<Scenario>& scenarios, const std::string& runs_dir,
                     std::vector<StudyRow>& rows, std::string& error);

std::string study_markdown(const std::vector<StudyRow>& rows);
std::string study_csv(const std::vector<StudyRow>& rows);
nlohmann::json study_json(const std::vector<StudyRow>& rows);

// out_dir/robustness.{md,csv,json} (atomically) and out_dir/robustness_<design>.png.
bool write_study(const std::vector<StudyRow>& rows, const std::string& runs_dir, const std::string& out_dir,
                 bool plot, std::string& error);

}  // namespace fopid::hil
