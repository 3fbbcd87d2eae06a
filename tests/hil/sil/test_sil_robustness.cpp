// The robustness study's outputs (fixture sil_robustness_table: fopid-hil-run over vcan on
// hil/scenarios/robustness/*.json, then fopid-hil-study): complete (D1 and D2 at the paper's
// x1, 3, 5, 8, 12, 17), consistent across markdown, CSV and JSON, plotted, and equal to the step
// metrics of the in-process simulation of the same discrete loop (hil/runner/reference_sim)
// within what the 1e-6 pu trace agreement allows.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "common/hosted/coeff_file.hpp"
#include "common/hosted/step_metrics.hpp"
#include "hil/runner/reference_sim.hpp"
#include "hil/runner/scenario.hpp"
#include "tests/hil/support/run_command.hpp"

namespace {

using fopid::hil::test::read_text;
namespace fs = std::filesystem;

const std::string kSil = FOPID_SIL_DIR;
const std::string kStudy = kSil + "/robustness";
const std::string kScen = std::string(FOPID_SOURCE_DIR) + "/hil/scenarios/robustness";

nlohmann::json rows() {
  const auto j = nlohmann::json::parse(read_text(kStudy + "/robustness.json"), nullptr, false);
  return j.is_object() && j.contains("rows") ? j["rows"] : nlohmann::json::array();
}

TEST(SilRobustness, TableCoversBothDesignsAtThePapersGains) {
  const auto r = rows();
  ASSERT_EQ(r.size(), 12u);
  std::set<std::pair<std::string, double>> seen;
  for (const auto& row : r) seen.insert({row["design"].get<std::string>(), row["gain"].get<double>()});
  for (const char* d : {"D1", "D2"}) {
    for (double g : {1.0, 3.0, 5.0, 8.0, 12.0, 17.0}) EXPECT_EQ(seen.count({d, g}), 1u) << d << " x" << g;
  }
}

TEST(SilRobustness, MarkdownCsvAndJsonAgree) {
  const auto r = rows();
  std::istringstream csv(read_text(kStudy + "/robustness.csv"));
  const std::string md = read_text(kStudy + "/robustness.md");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("scenario,design,gain,overshoot_pct", 0), 0u) << line;
  std::size_t i = 0;
  while (std::getline(csv, line)) {
    ASSERT_LT(i, r.size());
    std::vector<std::string> cells;
    std::istringstream ls(line);
    std::string c;
    while (std::getline(ls, c, ',')) cells.push_back(c);
    ASSERT_EQ(cells.size(), 12u) << line;
    EXPECT_EQ(cells[0], r[i]["scenario"].get<std::string>());
    EXPECT_NEAR(std::stod(cells[3]), r[i]["overshoot_pct"].get<double>(), 1e-6 * (1.0 + std::fabs(std::stod(cells[3]))));
    EXPECT_NEAR(std::stod(cells[6]), r[i]["iae"].get<double>(), 1e-6 * (1.0 + std::stod(cells[6])));
    // markdown row: "| D1 | 17 | <overshoot with one decimal> |"
    const std::string head = "| " + r[i]["design"].get<std::string>() + " | " + cells[2] + " | ";
    EXPECT_NE(md.find(head), std::string::npos) << head;
    ++i;
  }
  EXPECT_EQ(i, r.size());
  for (const char* png : {"robustness_d1.png", "robustness_d2.png"}) {
    ASSERT_TRUE(fs::exists(kStudy + "/" + png)) << png;
    EXPECT_GT(fs::file_size(kStudy + "/" + png), 10000u) << png;
    EXPECT_EQ(read_text(kStudy + "/" + png).substr(1, 3), "PNG") << png;
  }
}

TEST(SilRobustness, EveryRowEqualsTheInProcessSimulation) {
  for (const auto& row : rows()) {
    const std::string name = row["scenario"].get<std::string>();
    const std::string file = kScen + "/" + name.substr(std::string("robust_").size()) + ".json";
    fopid::hil::Scenario s;
    std::string error;
    ASSERT_TRUE(fopid::hil::load_scenario(file, s, error, kSil + "/coeffs")) << error;
    EXPECT_EQ(s.loop_gain_multiplier, row["gain"].get<double>()) << name;
    const fopid::hosted::CoeffFile c = fopid::hosted::load_coeff_file(s.coeffs_path);
    std::vector<fopid::hil::TraceRow> ref;
    ASSERT_TRUE(fopid::hil::reference_simulation(s, c, ref, error)) << error;
    std::vector<double> t, r, y;
    for (const auto& x : ref) {
      t.push_back(x.t_s);
      r.push_back(x.setpoint_pu);
      y.push_back(x.terminal_voltage_pu);
    }
    const auto m = fopid::hosted::step_metrics(
        t, r, y, fopid::hosted::StepWindow{.step_time_s = s.setpoint.points().front().first, .end_s = t.back()});
    // Traces agree within 1e-6 pu (test_sil_results), so the metrics agree to about that.
    EXPECT_NEAR(row["overshoot_pct"].get<double>(), m.overshoot_pct, 1e-3) << name;
    EXPECT_NEAR(row["iae"].get<double>(), m.iae, 1e-4) << name;
    EXPECT_NEAR(row["peak_pu"].get<double>(), m.peak_value, 1e-5) << name;
    EXPECT_NEAR(row["ss_error_pu"].get<double>(), m.steady_state_error, 1e-5) << name;
    if (m.rise_time_s > 0.0) {
      EXPECT_NEAR(row["rise_time_s"].get<double>(), m.rise_time_s, 1e-3) << name;
    } else {
      EXPECT_TRUE(row["rise_time_s"].is_null()) << name << ": not reached is reported as such";
    }
    EXPECT_TRUE(row["passed"].get<bool>()) << name << ": field command left its limits";
  }
}

}  // namespace
