// Checks on the outputs of the SIL run (fixture sil_scenarios_over_vcan): the real controller
// over vcan against the in-process reference, and the per-scenario verdicts.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "hil/can/candump_log.hpp"
#include "common/hosted/coeff_file.hpp"
#include "hil/runner/reference_sim.hpp"
#include "hil/runner/scenario.hpp"
#include "tests/hil/support/run_command.hpp"

namespace {

using fopid::hil::test::read_text;

const std::string kSil = FOPID_SIL_DIR;
const std::string kScen = std::string(FOPID_SOURCE_DIR) + "/hil/scenarios";

struct Trace {
  std::vector<double> t, v, cmd;
};

Trace read_trace(const std::string& path) {
  Trace tr;
  std::istringstream in(read_text(path));
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string cell;
    std::vector<std::string> cells;
    while (std::getline(ls, cell, ',')) cells.push_back(cell);
    if (cells.size() < 6) continue;
    tr.t.push_back(std::stod(cells[0]));
    tr.v.push_back(std::stod(cells[2]));
    tr.cmd.push_back(std::stod(cells[4]));
  }
  return tr;
}

void compare_with_reference(const std::string& name, const std::string& coeffs) {
  fopid::hil::Scenario s;
  std::string error;
  ASSERT_TRUE(fopid::hil::load_scenario(kScen + "/" + name + ".json", s, error, kSil + "/coeffs")) << error;
  const fopid::hosted::CoeffFile c = fopid::hosted::load_coeff_file(kSil + "/coeffs/" + coeffs);
  std::vector<fopid::hil::TraceRow> ref;
  ASSERT_TRUE(fopid::hil::reference_simulation(s, c, ref, error)) << error;
  const Trace vcan = read_trace(kSil + "/runs/" + name + "/trace.csv");
  ASSERT_EQ(vcan.t.size(), ref.size());
  double worst_v = 0.0, worst_cmd = 0.0;
  for (std::size_t k = 0; k < ref.size(); ++k) {
    worst_v = std::max(worst_v, std::abs(vcan.v[k] - ref[k].terminal_voltage_pu));
    worst_cmd = std::max(worst_cmd, std::abs(vcan.cmd[k] - ref[k].field_cmd_pu));
  }
  testing::Test::RecordProperty("max_abs_terminal_voltage_difference_pu", std::to_string(worst_v));
  EXPECT_LE(worst_v, 1e-6) << name << ": terminal voltage over vcan vs in-process reference";
  EXPECT_LE(worst_cmd, 1e-6) << name << ": field command over vcan vs in-process reference";
  // The response is a real step, not two flat lines that agree trivially.
  EXPECT_GT(*std::max_element(vcan.v.begin(), vcan.v.end()), 0.3);
}

TEST(SilOverVcan, B1StepEqualsInProcessReference) { compare_with_reference("b1_step", "b1.json"); }
TEST(SilOverVcan, B2StepEqualsInProcessReference) { compare_with_reference("b2_step", "b2.json"); }
TEST(SilOverVcan, B1DerivativeOnMeasurementEqualsInProcessReference) {
  compare_with_reference("b1_step_dmeas", "b1.json");
}
TEST(SilOverVcan, B2DerivativeOnMeasurementEqualsInProcessReference) {
  compare_with_reference("b2_step_dmeas", "b2.json");
}

TEST(SilOverVcan, EveryScenarioPassedItsAssertions) {
  const auto summary = nlohmann::json::parse(read_text(kSil + "/runs/summary.json"), nullptr, false);
  ASSERT_TRUE(summary.is_array());
  EXPECT_EQ(summary.size(), 18u);  // five steps (one with sensor noise), twelve fault classes, one realtime run
  for (const auto& s : summary) EXPECT_TRUE(s["passed"].get<bool>()) << s.dump();
}

TEST(SilOverVcan, RealtimeRunCompletesAndReportsItsJitter) {
  // Real time is reported, never asserted (it depends on the machine; in a UML guest 1 kHz cannot
  // be held). What must hold anyway: the run ends, the plant kept its schedule's count of periods
  // and recorded consistent lateness statistics. Kernel drops are reported too: a plant starved
  // of CPU long enough overflows even a 4 MiB queue (seen with the whole suite running at once).
  const auto m = nlohmann::json::parse(read_text(kSil + "/runs/realtime_b2_1s/metrics.json"));
  EXPECT_EQ(m["mode"], "realtime");
  EXPECT_EQ(m["frames"]["measurement_sent"].get<int>(), 1000);
  EXPECT_TRUE(m["frames"]["kernel_drops"].is_number_unsigned());
  EXPECT_GT(m["frames"]["commands_received"].get<int>(), 0);
  const auto& rt = m["realtime"];
  const double p50 = rt["plant_wakeup_late_p50_us"].get<double>();
  const double p99 = rt["plant_wakeup_late_p99_us"].get<double>();
  const double mx = rt["plant_wakeup_late_max_us"].get<double>();
  EXPECT_GE(p50, 0.0);
  EXPECT_LE(p50, p99);
  EXPECT_LE(p99, mx);
  EXPECT_LE(rt["missed_deadlines"].get<int>(), 1000);
  const Trace tr = read_trace(kSil + "/runs/realtime_b2_1s/trace.csv");
  EXPECT_EQ(tr.t.size(), 1000u);
  for (double u : tr.cmd) EXPECT_LE(std::abs(u), 5.0);
}

TEST(SilOverVcan, BusLogsAreCandumpCompatibleAndComplete) {
  // bus.log is written by fopid-bus-record from its own socket (kernel timestamps), frames.log by
  // the plant: both must parse, and the recorder must have seen every frame the plant sent or
  // received, and no other but the controller's first. The flood scenario puts ten foreign
  // frames a period on the bus on top.
  for (const char* name : {"b1_step", "fault_flood"}) {
    std::map<std::uint32_t, std::size_t> per_id[2];
    std::size_t total[2] = {0, 0};
    int i = 0;
    for (const char* file : {"bus.log", "frames.log"}) {
      std::istringstream in(read_text(kSil + "/runs/" + name + "/" + file));
      std::string line, error;
      while (std::getline(in, line)) {
        auto f = fopid::hil::parse_candump_line(line, error);
        ASSERT_TRUE(f.has_value()) << file << ": " << error << ": " << line;
        ++per_id[i][f->frame.error ? 0x20000000u | f->frame.id : f->frame.id];
        ++total[i];
      }
      ++i;
    }
    EXPECT_EQ(read_text(kSil + "/runs/" + name + "/bus_log.rc"), "0\n") << name << ": " << read_text(kSil + "/runs/" + name + "/bus_log.err");
    EXPECT_GT(per_id[0][0x100], 1000u) << name;
    // The controller's INIT step answers nobody and runs before the plant starts listening:
    // its command, status and status2 frames are on the bus, not in the plant's view.
    for (const std::uint32_t own : {0x110u, 0x140u, 0x141u}) {
      EXPECT_EQ(per_id[0][own], per_id[1][own] + 1) << name << " id " << own;
      per_id[0].erase(own);
      per_id[1].erase(own);
    }
    EXPECT_EQ(total[0], total[1] + 3) << name;
    EXPECT_EQ(per_id[0], per_id[1]) << name;
  }
}

}  // namespace
