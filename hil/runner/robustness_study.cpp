#include "hil/runner/robustness_study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "common/hosted/atomic_file.hpp"
#include "hil/runner/metrics_file.hpp"
#include "hil/runner/step_plot.hpp"

namespace fopid::hil {

namespace {

std::string design_label(const std::string& coeffs) {
  std::string stem = std::filesystem::path(coeffs).stem().string();
  for (auto& c : stem) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return stem;
}

// Metrics that were not reached (NaN) print as "-" in the markdown table.
std::string cell(double v, const char* spec) {
  if (std::isnan(v)) return "-";
  return fmt::format(fmt::runtime(spec), v);
}

}  // namespace

bool read_study_rows(const std::vector<Scenario>& scenarios, const std::string& runs_dir,
                     std::vector<StudyRow>& rows, std::string& error) {
  rows.clear();
  for (const auto& s : scenarios) {
    const std::string path = runs_dir + "/" + s.name + "/metrics.json";
    MetricsRecord m;
    if (!read_metrics_file(path, m, error)) {
      if (!std::filesystem::exists(path)) error = path + ": missing (did the run of " + s.name + " happen?)";
      return false;
    }
    if (!m.step) {
      error = path + ": no step metrics (the scenario has no set-point change)";
      return false;
    }
    StudyRow r{.scenario = s.name,
               .design = design_label(s.coeffs_as_written.empty() ? s.coeffs_path : s.coeffs_as_written),
               .gain = s.loop_gain_multiplier,
               .step = *m.step,
               .cmd_min_pu = m.field_cmd_min_pu,
               .cmd_max_pu = m.field_cmd_max_pu,
               .passed = m.passed};
    rows.push_back(r);
  }
  std::stable_sort(rows.begin(), rows.end(), [](const StudyRow& a, const StudyRow& b) {
    return a.design != b.design ? a.design < b.design : a.gain < b.gain;
  });
  return true;
}

std::string study_markdown(const std::vector<StudyRow>& rows) {
  std::string s =
      "| design | gain x | overshoot % | rise 10-90 % (s) | settling 2 % (s) | IAE | ss error (pu) | peak (pu) | "
      "command min..max (pu) |\n"
      "|--------|--------|-------------|------------------|------------------|-----|---------------|-----------|"
      "-----------------------|\n";
  for (const auto& r : rows) {
    s += fmt::format("| {} | {:g} | {:.1f} | {} | {} | {:.3f} | {:.2e} | {:.3f} | {:.2f}..{:.2f} |\n", r.design, r.gain,
                     r.step.overshoot_pct, cell(r.step.rise_time_s, "{:.3f}"), cell(r.step.settling_time_s, "{:.2f}"), r.step.iae,
                     r.step.steady_state_error, r.step.peak_value, r.cmd_min_pu, r.cmd_max_pu);
  }
  s += "\n`-`: not reached within the run. Metrics: common/hosted/step_metrics.hpp.\n";
  return s;
}

std::string study_csv(const std::vector<StudyRow>& rows) {
  std::string s =
      "scenario,design,gain,overshoot_pct,rise_time_s,settling_time_s,iae,ss_error_pu,peak_pu,cmd_min_pu,cmd_max_pu,"
      "passed\n";
  for (const auto& r : rows) {
    s += fmt::format("{},{},{:g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{}\n", r.scenario, r.design,
                     r.gain, r.step.overshoot_pct, r.step.rise_time_s, r.step.settling_time_s, r.step.iae, r.step.steady_state_error, r.step.peak_value,
                     r.cmd_min_pu, r.cmd_max_pu, r.passed ? 1 : 0);
  }
  return s;
}

nlohmann::json study_json(const std::vector<StudyRow>& rows) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& r : rows) {
    a.push_back({{"scenario", r.scenario}, {"design", r.design}, {"gain", r.gain}, {"overshoot_pct", r.step.overshoot_pct},
                 {"rise_time_s", r.step.rise_time_s}, {"settling_time_s", r.step.settling_time_s}, {"iae", r.step.iae},
                 {"ss_error_pu", r.step.steady_state_error}, {"peak_pu", r.step.peak_value}, {"cmd_min_pu", r.cmd_min_pu},
                 {"cmd_max_pu", r.cmd_max_pu}, {"passed", r.passed}});
  }
  return {{"study", "loop-gain robustness (exciter gain multiplier)"}, {"rows", a}};
}

bool write_study(const std::vector<StudyRow>& rows, const std::string& runs_dir, const std::string& out_dir,
                 bool plot, std::string& error) {
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) {
    error = "cannot create " + out_dir + ": " + ec.message();
    return false;
  }
  if (!hosted::write_file_atomically(out_dir + "/robustness.md", study_markdown(rows), error) ||
      !hosted::write_file_atomically(out_dir + "/robustness.csv", study_csv(rows), error) ||
      !hosted::write_file_atomically(out_dir + "/robustness.json", study_json(rows).dump(2) + "\n", error)) {
    return false;
  }
  if (!plot) return true;
  std::vector<std::string> designs;
  for (const auto& r : rows) {
    if (std::find(designs.begin(), designs.end(), r.design) == designs.end()) designs.push_back(r.design);
  }
  for (const auto& d : designs) {
    std::vector<CurveFile> curves;
    for (const auto& r : rows) {
      if (r.design == d) curves.push_back({runs_dir + "/" + r.scenario + "/trace.csv", fmt::format("x{:g}", r.gain)});
    }
    std::string lower = d;
    for (auto& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (!plot_overlay(curves, out_dir + "/robustness_" + lower + ".png",
                      d + ": terminal voltage at loop-gain multipliers (SIL over vcan, lockstep)", error)) {
      return false;
    }
  }
  return true;
}

}  // namespace fopid::hil
