#pragma once
// metrics.json, the verdict of one scenario run. fopid-hil-plant writes it; fopid-hil-run (its
// summary table) and fopid-hil-study (the robustness table) read it back. Its one writer and its
// one reader are here, so the two cannot drift apart.
// A metric the run did not determine (NaN, common/hosted/step_metrics.hpp) is null in the file and
// NaN again when read; a scenario without a set-point change has "step": null.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "hil/runner/run_report.hpp"

namespace fopid::hil {

nlohmann::json metrics_json(const Scenario& s, const PlantRunResult& r, const ScenarioMetrics& m,
                            const std::vector<AssertionResult>& verdicts);

// What the readers of metrics.json use of it.
struct MetricsRecord {
  bool passed = false;
  std::optional<hosted::StepMetrics> step;  // every field of the step metrics
  std::vector<AssertionResult> assertions;
  std::uint64_t lost_frames = 0;
  double field_cmd_min_pu = 0.0;
  double field_cmd_max_pu = 0.0;
  double command_rms_pu = 0.0;     // command.rms_about_mean_pu
  double saturation_time_s = 0.0;  // command.at_limits_s
};

// False with "PATH: why" when the file is missing, unreadable or not what metrics_json writes.
bool read_metrics_file(const std::string& path, MetricsRecord& out, std::string& error);

}  // namespace fopid::hil
