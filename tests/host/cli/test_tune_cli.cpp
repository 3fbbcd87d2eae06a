// Runs the built fopid-tune binary for `tune` and `study`: determinism across thread counts,
// the paper's Table 1 dominated at the paper's settings (exact mode), bad input -> exit 2 with the
// output directory untouched.
#include <gtest/gtest.h>

#include "cli_run.hpp"
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

namespace {

using namespace fopid::test;

std::set<std::string> listing(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

// A front file after its two comment lines (profile and origin), which are checked where they matter.
std::string table_of(const std::string& csv) {
  std::size_t at = 0;
  while (at < csv.size() && csv[at] == '#') at = csv.find('\n', at) + 1;
  return csv.substr(at);
}

}  // namespace

TEST(CliTune, SameSeedByteIdenticalAcrossRunsAndThreads) {
  const fs::path d = scratch();
  const std::string common = " --pop 40 --gen 15 --elite 6 --seed 11 --quiet --out ";
  const auto runs = run_each({"tune --threads 1" + common + (d / "t1a").string(),
                               "tune --threads 1" + common + (d / "t1b").string(),
                               "tune --threads 2" + common + (d / "t2").string()});
  for (const auto& r : runs) ASSERT_EQ(r.code, 0) << r.err;
  const CliRun& a = runs[0];
  const std::string ref = slurp(d / "t1a" / "pareto.csv");
  EXPECT_GT(ref.size(), 100u);
  EXPECT_EQ(ref, slurp(d / "t1b" / "pareto.csv"));
  EXPECT_EQ(ref, slurp(d / "t2" / "pareto.csv"));
  EXPECT_EQ(ref.rfind("# profile: {\"ts_s\":0.001,", 0), 0u) << ref.substr(0, 200);
  EXPECT_NE(ref.find("\n# front: ideal (approx exact)\n"), std::string::npos);
  EXPECT_EQ(table_of(ref).substr(0, table_of(ref).find('\n')),
            "wgc_rad_s,pm_deg,kp,ki,kd,lambda,mu,closed_loop_stable,gm_db,wpc_rad_s,min_pm_deg,ms,integral_action");
  EXPECT_TRUE(fs::exists(d / "t2" / "pareto.png"));
  EXPECT_TRUE(a.out.empty());
  EXPECT_TRUE(a.err.empty()) << "--quiet printed: " << a.err;
  // Another seed gives another front.
  const auto e = run("tune --threads 2 --pop 40 --gen 15 --elite 6 --seed 12 --quiet --out " +
                     (d / "s12").string());
  ASSERT_EQ(e.code, 0);
  EXPECT_NE(ref, slurp(d / "s12" / "pareto.csv"));
}

// Paper settings (FOPID, henon, gamultiobj, 200 x 150, elite 30, Pareto fraction 0.35, exact
// operators) with the crossover fraction 0.2 of the paper's sweep: the front dominates A1, B1, C1.
TEST(CliTune, PaperSettingsFrontDominatesTable1Fopid) {
  const fs::path d = scratch() / "paper";
  const auto r = run("tune --preset paper --controller fopid --rng henon --operators gamultiobj --pop 200 "
                     "--gen 150 --seed 0 --cr 0.2 --approx exact --threads 2 --quiet --out " + d.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(d / "run.json"));
  ASSERT_EQ(j["paper_table1"].size(), 3u);
  for (const auto& p : j["paper_table1"]) EXPECT_TRUE(p["dominated_by_front"].get<bool>()) << p["id"];
  EXPECT_EQ(j["hypervolume"]["per_generation"].size(), 151u);
  EXPECT_GT(j["hypervolume"]["final"].get<double>(), 0.0);
  EXPECT_EQ(j["evaluations"].get<int>(), 200 + 150 * 170);
  // Independent check of the dominance claim from pareto.csv itself.
  std::istringstream csv(table_of(slurp(d / "pareto.csv")));
  std::string line;
  std::getline(csv, line);
  const double table1[3][2] = {{5.30366, 114.23}, {48.91055, 79.09}, {111.1908, 48.28}};
  bool dominated[3] = {false, false, false};
  while (std::getline(csv, line)) {
    const double w = std::stod(line.substr(0, line.find(',')));
    const double pm = std::stod(line.substr(line.find(',') + 1));
    for (int k = 0; k < 3; ++k) {
      dominated[k] = dominated[k] || (w >= table1[k][0] && pm >= table1[k][1]);
    }
  }
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(dominated[k]) << k;
}

TEST(CliTune, PidAndFopidFrontsShareOnePlot) {
  const fs::path d = scratch() / "both";
  ASSERT_EQ(run("tune --controller pid --pop 20 --gen 4 --elite 2 --quiet --out " + d.string()).code, 0);
  ASSERT_EQ(run("tune --controller fopid --pop 20 --gen 4 --elite 2 --quiet --out " + d.string()).code, 0);
  const std::string gp = slurp(d / "pareto.gp");
  EXPECT_NE(gp.find("pareto_pid.csv"), std::string::npos);
  EXPECT_NE(gp.find("pareto_fopid.csv"), std::string::npos);
  EXPECT_TRUE(fs::exists(d / "pareto.png"));
  // PID rows carry lambda = mu = 1.
  std::istringstream csv(table_of(slurp(d / "pareto_pid.csv")));
  std::string line;
  std::getline(csv, line);
  ASSERT_TRUE(std::getline(csv, line));
  EXPECT_NE(line.find(",1,1,1,"), std::string::npos) << line;
}

TEST(CliTune, BadInputExitsTwoAndLeavesDirUntouched) {
  const fs::path d = scratch() / "keep";
  fs::create_directories(d);
  std::ofstream(d / "sentinel.txt") << "x";
  const auto before = listing(d);
  const fs::path file = scratch() / "plain_file";
  std::ofstream(file) << "x";
  const struct {
    std::string args, names;
  } cases[] = {
      {"tune --pop 3 --out " + d.string(), "--pop"},
      {"tune --gen 0 --out " + d.string(), "--gen"},
      {"tune --bounds 0,10,5,1,0,10,0,2,0,2 --out " + d.string(), "reversed"},
      {"tune --bounds 0,10,0,nan,0,10,0,2,0,2 --out " + d.string(), "--bounds"},
      {"tune --bounds 0,10,0,inf,0,10,0,2,0,2 --out " + d.string(), "--bounds"},
      {"tune --rng mersenne --out " + d.string(), "--rng"},
      {"tune --out " + (file / "sub").string(), "--out"},
      {"tune --out " + file.string(), "not a directory"},
      {"tune --cr 1.5 --out " + d.string(), "--cr"},
      {"study --rng henon,bogus --seeds 3 --out " + d.string(), "--rng"},
      {"study --seeds 1 --out " + d.string(), "--seeds"},
      {"tune --approx discrete --bounds 0,10,0,10,0,10,0,2,0,1.9 --out " + d.string(), "lambda in [0, 1]"},
      {"tune --approx discrete --bounds 0,10,0,10,0,10,0,1,0,2 --out " + d.string(), "mu in [0, 2)"},
      {"tune --approx discrete --ts 0.01 --band 0.01,1000 --out " + d.string(), "Nyquist"},
      {"tune --approx discrete --ts 0 --out " + d.string(), "--ts"},
      {"tune --max-noise-gain 1000 --out " + d.string(), "--max-noise-gain needs --approx discrete"},
      {"tune --approx discrete --max-noise-gain -1 --out " + d.string(), "--max-noise-gain"},
      {"tune --approx discrete --realization q15 --out " + d.string(), "--realization"},
      {"tune --archive 1 --out " + d.string(), "--archive"},
      {"tune --operators gamultiobj,sbx --out " + d.string(), "--operators: 'sbx' is not gamultiobj or canonical"},
      {"tune --operators gamultiobj,canonical --out " + d.string(), "--operators lists 2 operator sets for 1 --restarts"},
      {"tune --refine-extend 1.5 --out " + d.string(), "--refine-extend"},
      {"tune --refine-relative -0.5 --out " + d.string(), "--refine-relative"},
      {"tune --refine-ends 2 --out " + d.string(), "--refine-ends"},
      {"tune --refine-bisect -0.1 --out " + d.string(), "--refine-bisect"},
      {"tune --refine-bisect nan --out " + d.string(), "--refine-bisect"},
      {"tune --refine-repair 0.5 --refine-bisect 0.5 --out " + d.string(), "--refine-bisect"},
      {"tune --refine-repair 1 --out " + d.string(), "--refine-repair"},
      {"tune --refine-gaps 1.5 --out " + d.string(), "--refine-gaps"},
      {"tune --refine-bisect-steps 0 --out " + d.string(), "--refine-bisect-steps"},
      {"tune --refine-bisect-steps 53 --out " + d.string(), "--refine-bisect-steps"},
      {"tune --refine-bisect-steps -3 --out " + d.string(), "--refine-bisect-steps"},
      {"tune --refine-bisect-steps 1e300 --out " + d.string(), "--refine-bisect-steps"},
      {"tune --refine-repair-edge 53 --out " + d.string(), "--refine-repair-edge"},
      {"tune --refine-repair-edge nan --out " + d.string(), "--refine-repair-edge"},
      {"tune --log-init 1.5 --out " + d.string(), "--log-init"},
      {"tune --log-init -1e300 --out " + d.string(), "--log-init"},
      {"tune --log-init nan --out " + d.string(), "--log-init"},
      {"tune --log-gains kp,lambda --out " + d.string(), "--log-gains: 'lambda' is not kp, ki or kd"},
      {"tune --log-gains kd,kd --out " + d.string(), "--log-gains: 'kd' is listed twice"},
      {"tune --log-gains '' --out " + d.string(), "--log-gains: '' is not kp, ki or kd"},
      {"tune --objectives wgc,pm,noise --out " + d.string(), "--objectives wgc,pm,noise needs --approx discrete"},
      {"tune --approx discrete --objectives wgc,noise --out " + d.string(), "--objectives must be wgc,pm or wgc,pm,noise"},
      // Counts do not wrap or clamp, and a run that could not finish or fit is refused up front.
      {"tune --gen -1 --out " + d.string(), "--gen: '-1' is negative"},
      {"tune --pop -1 --out " + d.string(), "--pop: '-1' is negative"},
      {"tune --seed -5 --out " + d.string(), "--seed: '-5' is negative"},
      {"tune --seed 18446744073709551616 --out " + d.string(), "beyond the range"},
      {"tune --pop 100000000 --out " + d.string(), "GB of memory"},
      {"tune --gen 9223372036854775807 --out " + d.string(), "--gen"},
      {"study --seeds -1 --out " + d.string(), "--seeds"},
      {"study --seeds 9223372036854775807 --out " + d.string(), "runs"},
      {"tune --max-ms 1e309 --out " + d.string(), "beyond the range of a double"},
      {"tune --step-test " + (scratch() / "absent.json").string() + " --approx discrete --out " + d.string(), "absent.json"},
      {"tune --step-test " + file.string() + " --approx discrete --out " + d.string(), "not valid JSON"},
  };
  for (const auto& c : cases) {
    expect_usage_error(c.args, c.names);
    EXPECT_EQ(listing(d), before) << c.args;
  }
}

// tune --step-test: every design of the deployed front meets the step criteria, checked by
// another program (fopid-tune simulate, the prediction a SIL verdict compares with) under the
// test's conditions; run.json records the test. A step test on the ideal loop, or naming an
// unknown criterion, is refused naming the flag or the field.
TEST(CliTune, AStepTestKeepsOnlyDesignsWhoseStepMeetsItsCriteria) {
  const fs::path d = scratch() / "step_test";
  fs::create_directories(d);
  std::ofstream(d / "test.json") << R"({"duration_s": 3, "step": {"at_s": 0.1, "to_pu": 1}, "setpoint_rate_pu_s": 5,
      "sensor_noise": {"std_pu": 1e-4, "seed": 1}, "field_limits_pu": [-5, 5],
      "metrics": {"ss_error": {"abs_max": 0.01}, "saturation_time_s": {"max": 0.1}, "command_rms_pu": {"max": 0.1}}})";
  const auto r = run("tune --approx discrete --max-noise-gain 1000 --bounds 0.1,10,0.1,10,0,10,0,1,0,1.999 --pop 30 "
                     "--gen 10 --elite 4 --cr 0.2 --seed 3 --quiet --step-test " + (d / "test.json").string() +
                     " --out " + (d / "run").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(d / "run" / "run.json"));
  EXPECT_EQ(j["config"]["step_test"]["metrics"]["ss_error"]["abs_max"], 0.01);
  // With a step test the default preset keeps intermediate crossover (README: SBX finds no feasible design).
  EXPECT_EQ(j["config"]["operators"], "gamultiobj");
  const auto rows = csv_rows(table_of(slurp(d / "run" / "pareto.csv")));
  ASSERT_GE(rows.size(), 2u);
  for (const auto& row : rows) {
    const auto c = csv_fields(row);
    const auto s = run("simulate --controller fopid --gains " + c[2] + "," + c[3] + "," + c[4] + "," + c[5] + "," + c[6] +
                       " --duration 3 --step 0.1:1 --setpoint-rate 5 --sensor-noise 1e-4 --noise-seed 1"
                       " --field-limits=-5,5 --format json --out " + (d / "trace.csv").string());
    ASSERT_EQ(s.code, 0) << s.err;
    const auto p = nlohmann::json::parse(s.out);
    EXPECT_LE(std::abs(p["step"]["ss_error_pu"].get<double>()), 0.01) << row;
    EXPECT_LE(p["command"]["at_limits_s"].get<double>(), 0.1) << row;
    EXPECT_LE(p["command"]["rms_about_mean_pu"].get<double>(), 0.1) << row;
  }
  expect_usage_error("tune --step-test " + (d / "test.json").string() + " --out " + (d / "x").string(),
                     "--step-test needs --approx discrete");
  std::ofstream(d / "bad.json") << R"({"metrics": {"overshoot": {"max": 5}}})";
  expect_usage_error("tune --approx discrete --step-test " + (d / "bad.json").string() + " --out " + (d / "x").string(),
                     "step_test.metrics.overshoot: unknown metric");
  EXPECT_FALSE(fs::exists(d / "x"));
}

// tune --approx discrete: the front of the loop as deployed. Deterministic across thread counts,
// recorded as such in run.json, and every row is what `evaluate --approx discrete --batch` (the
// analysis command a user would run on the picked design) reports for the same gains.
TEST(CliTune, DiscreteFrontIsTheDeployedLoopsAndDeterministic) {
  const fs::path d = scratch();
  const std::string common = " --approx discrete --ts 1e-3 --realization float32 --band 0.01,1000 "
                             "--pop 30 --gen 8 --elite 4 --cr 0.2 --seed 3 --quiet --out ";
  for (const auto& r : run_each({"tune --threads 1" + common + (d / "d1").string(),
                                 "tune --threads 2" + common + (d / "d2").string()})) {
    ASSERT_EQ(r.code, 0) << r.err;
  }
  const std::string front = slurp(d / "d1" / "pareto.csv");
  EXPECT_EQ(front, slurp(d / "d2" / "pareto.csv"));
  const auto j = nlohmann::json::parse(slurp(d / "d1" / "run.json"));
  EXPECT_EQ(j["config"]["approx"], "discrete");
  EXPECT_EQ(j["config"]["discrete"]["realization"], "float32");
  EXPECT_EQ(j["config"]["discrete"]["delay_samples"], 1);
  EXPECT_DOUBLE_EQ(j["config"]["upper_bounds"][3].get<double>(), 1.0);

  // Gains of the front into a batch file, evaluated by the analysis command.
  std::vector<std::vector<double>> rows;
  // pareto.csv prints shortest round-trip decimals, so the gains pass through text unchanged.
  std::string batch = "kp,ki,kd,lambda,mu\n";
  for (const auto& row : csv_rows(front)) {
    const auto cols = csv_fields(row);
    std::vector<double> v;
    for (const auto& f : cols) v.push_back(std::stod(f));
    rows.push_back(v);
    batch += cols[2] + "," + cols[3] + "," + cols[4] + "," + cols[5] + "," + cols[6] + "\n";
  }
  ASSERT_GE(rows.size(), 3u);
  std::ofstream(d / "batch.csv") << batch;
  const auto e = run("evaluate --controller fopid --approx discrete --ts 1e-3 --realization float32 "
                     "--band 0.01,1000 --batch " + (d / "batch.csv").string());
  ASSERT_EQ(e.code, 0) << e.err;
  const std::string header = e.out.substr(0, e.out.find('\n'));
  EXPECT_EQ(header.substr(0, header.find(",wgc")), "kp,ki,kd,lambda,mu") << header;
  std::size_t k = 0;
  for (const auto& line : csv_rows(e.out)) {
    if (k >= rows.size()) break;
    const auto cols = csv_fields(line);
    ASSERT_GE(cols.size(), 7u) << line;
    EXPECT_NEAR(std::stod(cols[5]), rows[k][0], 1e-9 * rows[k][0]) << "row " << k << " wgc";
    EXPECT_NEAR(std::stod(cols[6]), rows[k][1], 1e-9) << "row " << k << " pm";
    ++k;
  }
  EXPECT_EQ(k, rows.size());
  // The front file itself is a batch file: the same rows, the same figures.
  const auto direct = run("evaluate --controller fopid --approx discrete --ts 1e-3 --realization float32 "
                          "--band 0.01,1000 --batch " + (d / "d1" / "pareto.csv").string());
  ASSERT_EQ(direct.code, 0) << direct.err;
  EXPECT_EQ(direct.out, e.out);
  // The deployed front says so, and so does its run record.
  EXPECT_NE(front.find("\n# front: deployed (approx discrete)\n"), std::string::npos);
  EXPECT_EQ(j["config"]["profile"]["realization"], "float32");
}

TEST(CliStudy, WritesStatisticsAndBoxPlot) {
  const fs::path d = scratch() / "study";
  const auto r = run("study --controller pid --rng henon,logistic,prng --seeds 3 --pop 12 --gen 3 "
                     "--elite 2 --quiet --out " + d.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(d / "study.json"));
  EXPECT_EQ(j["arms"].size(), 3u);
  EXPECT_EQ(j["pairwise"].size(), 3u);
  EXPECT_TRUE(fs::exists(d / "study_box.png"));
  EXPECT_TRUE(fs::exists(d / "study.csv"));
}

// The tuner's defaults against --preset paper: what each records in run.json, and the default
// preset's machinery (archive, corner start, refinement) byte-identical across thread counts.
TEST(CliTune, DefaultPresetAndPaperPreset) {
  const fs::path d = scratch();
  const std::string small = " --pop 40 --gen 10 --elite 6 --seed 4 --quiet --out ";
  for (const auto& r : run_each({"tune --threads 1" + small + (d / "pa").string(),
                                 "tune --threads 2" + small + (d / "pb").string(),
                                 "tune --preset paper --threads 2" + small + (d / "pp").string(),
                                 "tune --controller pid --threads 1" + small + (d / "qa").string(),
                                 "tune --controller pid --threads 2" + small + (d / "qb").string()})) {
    ASSERT_EQ(r.code, 0) << r.err;
  }
  EXPECT_EQ(slurp(d / "pa" / "pareto.csv"), slurp(d / "pb" / "pareto.csv"));
  // The PID's preset bisects instead of repairing, at any thread count to the same bytes.
  EXPECT_EQ(slurp(d / "qa" / "pareto.csv"), slurp(d / "qb" / "pareto.csv"));
  const auto jq = nlohmann::json::parse(slurp(d / "qa" / "run.json"));
  EXPECT_DOUBLE_EQ(jq["config"]["refinement"]["bisect_share"].get<double>(), 0.2);
  EXPECT_DOUBLE_EQ(jq["config"]["refinement"]["repair_share"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(jq["config"]["log_init"]["share"].get<double>(), 0.0);
  EXPECT_LE(jq["evaluations"].get<int>(), 40 + 10 * 34 + 38 * 40);
  EXPECT_GE(jq["evaluations"].get<int>(), 40 + 10 * 34 + 38 * 32);
  const auto ja = nlohmann::json::parse(slurp(d / "pa" / "run.json"));
  const auto jp = nlohmann::json::parse(slurp(d / "pp" / "run.json"));
  EXPECT_EQ(ja["config"]["archive_size"], 200);
  EXPECT_EQ(ja["config"]["refinement"]["rounds"], 38);
  EXPECT_EQ(ja["config"]["corners"], true);
  EXPECT_DOUBLE_EQ(ja["config"]["log_init"]["share"].get<double>(), 0.5);  // the ideal FOPID's
  EXPECT_DOUBLE_EQ(ja["config"]["log_init"]["decades"].get<double>(), 3.0);
  EXPECT_EQ(ja["config"]["log_init"]["gains"], nlohmann::json({"kp", "ki", "kd"}));
  EXPECT_DOUBLE_EQ(jp["config"]["log_init"]["share"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(ja["config"]["cr"].get<double>(), 0.2);
  // The repair's line searches spend at most 0.6 of each round's 40 evaluations, the rest are children.
  EXPECT_LE(ja["evaluations"].get<int>(), 40 + 10 * 34 + 38 * 40);
  EXPECT_GE(ja["evaluations"].get<int>(), 40 + 10 * 34 + 38 * 16);
  EXPECT_DOUBLE_EQ(ja["config"]["refinement"]["gap_share"].get<double>(), 0.6);
  EXPECT_DOUBLE_EQ(ja["config"]["refinement"]["repair_share"].get<double>(), 0.6);
  EXPECT_DOUBLE_EQ(jp["config"]["refinement"]["gap_share"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(jp["config"]["refinement"]["repair_share"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(ja["config"]["refinement"]["bisect_share"].get<double>(), 0.0);  // the FOPID's
  EXPECT_EQ(ja["config"]["refinement"]["bisect_steps"], 12);
  EXPECT_EQ(ja["config"]["refinement"]["repair_edge_steps"], 8);
  EXPECT_EQ(jp["config"]["refinement"]["bisect_steps"], 6);
  EXPECT_EQ(jp["config"]["refinement"]["repair_edge_steps"], 0);
  EXPECT_EQ(ja["hypervolume"]["per_generation"].size(), 11u + 38u);
  EXPECT_DOUBLE_EQ(ja["config"]["refinement"]["extension_share"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(ja["config"]["refinement"]["relative_share"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(jp["config"]["refinement"]["relative_share"].get<double>(), 0.0);
  EXPECT_EQ(ja["config"]["operators"], "gamultiobj");
  EXPECT_EQ(jp["config"]["archive_size"], 0);
  EXPECT_EQ(jp["config"]["refinement"]["rounds"], 0);
  EXPECT_DOUBLE_EQ(jp["config"]["refinement"]["extension_share"].get<double>(), 0.0);
  EXPECT_EQ(jp["config"]["corners"], false);
  EXPECT_DOUBLE_EQ(jp["config"]["cr"].get<double>(), 0.8);
  EXPECT_EQ(jp["evaluations"], 40 + 10 * 34);
  // The deployed problem's default is SBX with polynomial mutation, 40 generations of N children;
  // operators given explicitly win, and the paper preset keeps gamultiobj.
  for (const auto& r : run_each({"tune --approx discrete --pop 20 --quiet --out " + (d / "da").string(),
                                 "tune --approx discrete --operators gamultiobj --pop 20 --elite 4 --gen 5 --quiet --out " +
                                     (d / "dg").string(),
                                 "tune --preset paper --approx discrete --pop 20 --elite 4 --gen 5 --quiet --out " +
                                     (d / "dp").string()})) {
    ASSERT_EQ(r.code, 0) << r.err;
  }
  const auto jd = nlohmann::json::parse(slurp(d / "da" / "run.json"));
  EXPECT_EQ(jd["config"]["operators"], "canonical");
  EXPECT_EQ(jd["config"]["gen"], 40);
  // The deployed FOPID draws kp and ki log-uniformly, kd uniformly.
  EXPECT_DOUBLE_EQ(jd["config"]["log_init"]["share"].get<double>(), 0.5);
  EXPECT_EQ(jd["config"]["log_init"]["gains"], nlohmann::json({"kp", "ki"}));
  // 109 rounds of 20 evaluations at most, 0.3 of them repair and 0.3 bisections, which stop early
  // when no child of a round left the feasible set.
  EXPECT_LE(jd["evaluations"].get<int>(), 20 + 40 * 20 + 109 * 20);
  EXPECT_GE(jd["evaluations"].get<int>(), 20 + 40 * 20 + 109 * 8);
  EXPECT_EQ(jd["config"]["refinement"]["rounds"], 109);
  EXPECT_DOUBLE_EQ(jd["config"]["refinement"]["ends_share"].get<double>(), 0.1);
  EXPECT_DOUBLE_EQ(jd["config"]["refinement"]["bisect_share"].get<double>(), 0.3);
  EXPECT_DOUBLE_EQ(jd["config"]["refinement"]["repair_share"].get<double>(), 0.3);
  EXPECT_EQ(jd["config"]["refinement"]["bisect_steps"], 12);
  EXPECT_EQ(jd["config"]["refinement"]["repair_edge_steps"], 8);
  const auto jg = nlohmann::json::parse(slurp(d / "dg" / "run.json"));  // --operators given: not the SBX preset
  EXPECT_EQ(jg["config"]["refinement"]["rounds"], 38);
  EXPECT_DOUBLE_EQ(jg["config"]["refinement"]["bisect_share"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(jg["config"]["log_init"]["share"].get<double>(), 0.0);
  EXPECT_EQ(nlohmann::json::parse(slurp(d / "dg" / "run.json"))["config"]["operators"], "gamultiobj");
  EXPECT_EQ(nlohmann::json::parse(slurp(d / "dp" / "run.json"))["config"]["operators"], "gamultiobj");
}

// tune --objectives wgc,pm,noise: the trade-off surface of the deployed controller. The same seed
// writes the same bytes at 1 and 2 threads; every row's noise gain is what `evaluate --approx
// discrete --batch` reports for its gains; no row beats another in all three objectives, and some
// are beaten in (wgc, PM) alone (they stay for their lower noise gain); run.json states the 3-D
// convention; the plot has the coloured front and the noise projection.
TEST(CliTune, NoiseObjectiveWritesTheTradeOffSurface) {
  const fs::path d = scratch() / "surface";
  const std::string common = " --approx discrete --ts 1e-3 --realization float32 --band 0.01,1000 --objectives "
                             "wgc,pm,noise --pop 30 --gen 8 --elite 4 --refine 3 --seed 5 --quiet --out ";
  for (const auto& r : run_each({"tune --threads 1" + common + (d / "t1").string(),
                                 "tune --threads 2" + common + (d / "t2").string()})) {
    ASSERT_EQ(r.code, 0) << r.err;
  }
  const std::string front = slurp(d / "t1" / "pareto.csv");
  EXPECT_EQ(front, slurp(d / "t2" / "pareto.csv"));
  const std::string header = table_of(front).substr(0, table_of(front).find('\n'));
  EXPECT_EQ(header, "wgc_rad_s,pm_deg,kp,ki,kd,lambda,mu,closed_loop_stable,gm_db,wpc_rad_s,min_pm_deg,ms,"
                    "integral_action,noise_gain");
  std::vector<std::array<double, 3>> points;
  for (const auto& row : csv_rows(front)) {
    const auto c = csv_fields(row);
    ASSERT_EQ(c.size(), 14u) << row;
    points.push_back({std::stod(c[0]), std::stod(c[1]), std::stod(c[13])});
  }
  ASSERT_GE(points.size(), 5u);
  std::size_t beaten_in_the_plane = 0;
  for (const auto& p : points) {
    bool in_plane = false;
    for (const auto& q : points) {
      const bool plane = q[0] >= p[0] && q[1] >= p[1] && (q[0] > p[0] || q[1] > p[1]);
      in_plane = in_plane || plane;
      EXPECT_FALSE((plane && q[2] <= p[2]) || (q[0] >= p[0] && q[1] >= p[1] && q[2] < p[2]))
          << "(" << q[0] << ", " << q[1] << ", " << q[2] << ") dominates (" << p[0] << ", " << p[1] << ", " << p[2]
          << ")";
    }
    beaten_in_the_plane += in_plane ? 1 : 0;
  }
  EXPECT_GT(beaten_in_the_plane, 0u);
  // The analysis command on the front file (it reads pareto.csv as a batch) reports the same noise gains.
  const auto e = run("evaluate --controller fopid --approx discrete --ts 1e-3 --realization float32 "
                     "--band 0.01,1000 --batch " + (d / "t1" / "pareto.csv").string());
  ASSERT_EQ(e.code, 0) << e.err;
  const auto eval_header = csv_fields(e.out.substr(0, e.out.find('\n')));
  const auto noise_col = static_cast<std::size_t>(
      std::find(eval_header.begin(), eval_header.end(), "noise_gain") - eval_header.begin());
  ASSERT_LT(noise_col, eval_header.size());
  const auto evaluated = csv_rows(e.out);
  ASSERT_EQ(evaluated.size(), points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double g = std::stod(csv_fields(evaluated[k])[noise_col]);
    EXPECT_NEAR(points[k][2], g, 1e-6 * g) << "row " << k;
  }
  const auto j = nlohmann::json::parse(slurp(d / "t1" / "run.json"));
  EXPECT_EQ(j["config"]["objectives"], "wgc,pm,noise");
  EXPECT_EQ(j["hypervolume"]["reference"], nlohmann::json::array({0.0, 0.0, 1e8}));
  EXPECT_NE(j["hypervolume"]["convention"].get<std::string>().find("rad/s*deg*decade"), std::string::npos);
  EXPECT_EQ(j["hypervolume"]["per_generation"].size(), 1u + 8u + 3u);
  EXPECT_GT(j["hypervolume"]["final"].get<double>(), 0.0);
  const std::string gp = slurp(d / "t1" / "pareto.gp");
  EXPECT_NE(gp.find("set multiplot layout 1,2"), std::string::npos);
  EXPECT_NE(gp.find("using 1:14:(log10($14))"), std::string::npos) << gp;
  EXPECT_NE(gp.find("using 1:2:(log10($14)) with points pt 7 ps 0.6 lc palette"), std::string::npos) << gp;
  EXPECT_TRUE(fs::exists(d / "t1" / "pareto.png"));
}
