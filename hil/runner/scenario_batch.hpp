#pragma once
// Runs a batch of scenarios in one vcan sandbox (one UML boot serves them all): for each, candump
// -L records the bus, fopid-ctrl runs the controller and fopid-hil-plant the plant; afterwards the
// host draws the step plots and collects metrics.json.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hil/runner/scenario.hpp"

namespace fopid::hil {

struct BatchOptions {
  std::string out_dir;       // absolute; DIR/<scenario name>/ per scenario
  std::string ctrl_path;     // fopid-ctrl
  std::string plant_path;    // fopid-hil-plant
  std::string sandbox_path;  // fopid-vcan-sandbox
  std::string sandbox_mode = "auto";
  int timeout_s = 600;
  bool plot = true;
  // candump -L of the whole bus into <scenario>/bus.log. In a UML guest the extra reader costs
  // a wake-up and two syscalls per frame (about a third of a lockstep run's wall time).
  bool record_bus = true;
};

struct BatchResult {
  int sandbox_rc = 0;                 // 0, or the sandbox's own failure code (90..99)
  std::vector<nlohmann::json> metrics;  // per scenario; null when the plant wrote none
  std::vector<bool> passed;
  bool all_passed = false;
  std::string table;                  // human-readable summary
};

// `paths[i]` is the file `scenarios[i]` was loaded from (the plant process reads it again).
bool run_batch(const std::vector<Scenario>& scenarios, const std::vector<std::string>& paths, const BatchOptions& opt,
               BatchResult& result, std::string& error);

// The directory of the running executable (where the sibling tools live).
std::string executable_dir();

}  // namespace fopid::hil
