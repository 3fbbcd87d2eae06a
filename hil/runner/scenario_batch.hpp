#pragma once
// Runs a batch of scenarios in one vcan sandbox (one UML boot serves them all): for each, a
// recorder logs the whole bus, fopid-ctrl runs the controller and fopid-hil-plant the plant;
// afterwards the host draws the step plots and collects metrics.json.
#include <string>
#include <vector>

#include "hil/runner/scenario.hpp"

namespace fopid::hil {

struct BatchOptions {
  std::string out_dir;       // absolute; DIR/<scenario name>/ per scenario
  std::string ctrl_path;     // fopid-ctrl
  std::string plant_path;    // fopid-hil-plant
  std::string sandbox_path;  // fopid-vcan-sandbox
  std::string sandbox_mode;  // auto, host, uml, qemu; empty: the sandbox's default
  int timeout_s = 600;
  bool plot = true;
  // Who records the whole bus into <scenario>/bus.log (candump -L format, kernel timestamps):
  //   batched  fopid-bus-record, recvmmsg between short sleeps: a few system calls per batch
  //   candump  can-utils' candump -L: a wake-up and two system calls per frame, which in a UML
  //            guest takes a 10 s lockstep run from 4.3 s to 7.3 s of wall time
  //   none     no bus.log (frames.log, the plant's view of every frame, stays)
  // The recorder's exit code goes to <scenario>/bus_log.rc (fopid-bus-record: 3 = frames lost).
  enum class BusLog { batched, candump, none };
  BusLog bus_log = BusLog::batched;
  std::string recorder_path;  // fopid-bus-record
};

struct BatchResult {
  int sandbox_rc = 0;                 // 0, or the sandbox's own failure code (90..99)
  std::vector<bool> passed;
  bool all_passed = false;
  std::string table;                  // human-readable summary
};

// `paths[i]` is the file `scenarios[i]` was loaded from (the plant process reads it again).
bool run_batch(const std::vector<Scenario>& scenarios, const std::vector<std::string>& paths, const BatchOptions& opt,
               BatchResult& result, std::string& error);

// The fopid-ctrl command line of scenario `s` as the guest script runs it (the interface is the
// shell variable $iface).
std::string controller_command(const Scenario& s, const std::string& ctrl_path);

// Runs that command with --check on the host: false and fopid-ctrl's message when it would
// refuse the coefficient file or an argument.
bool check_controller(const Scenario& s, const std::string& ctrl_path, std::string& error);

// The directory of the running executable (where the sibling tools live).
std::string executable_dir();

}  // namespace fopid::hil
