#pragma once
// The outputs of one scenario: the step metrics and assertion verdicts (saved as metrics.json by
// hil/runner/metrics_file.hpp), trace.csv and frames.log (candump -L).
#include <string>
#include <vector>

#include "common/hosted/command_activity.hpp"
#include "common/hosted/step_metrics.hpp"
#include "hil/runner/plant_loop.hpp"
#include "hil/runner/scenario.hpp"

namespace fopid::hil {

struct AssertionResult {
  std::string name;
  bool passed = false;
  std::string detail;
};

// Metrics of the first set-point change (the step) on the terminal voltage, or nullopt-like
// `has_step` false when the set-point never changes.
struct ScenarioMetrics {
  bool has_step = false;
  hosted::StepMetrics step;
  // The field command over the whole run (common/hosted/command_activity.hpp), against the
  // plant's field limits.
  hosted::CommandActivity command{};
};

ScenarioMetrics compute_metrics(const Scenario& s, const PlantRunResult& r);

// Evaluates the scenario's "assert" block (typed and checked when the scenario was read).
// The field-command bounds are always checked (by default against the plant's field limits).
std::vector<AssertionResult> evaluate_assertions(const Scenario& s, const PlantRunResult& r, const ScenarioMetrics& m);

std::string trace_csv(const PlantRunResult& r);
std::string frames_log(const PlantRunResult& r);


const char* state_name(int state);
int state_from_name(const std::string& name);  // -1 when unknown
std::vector<std::string> fault_flag_names(int flags);
int fault_flag_from_name(const std::string& name);  // 0 when unknown

}  // namespace fopid::hil
