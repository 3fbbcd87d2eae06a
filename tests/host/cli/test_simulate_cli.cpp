// fopid-tune simulate: writes the deployed loop's trace; bad input exits 2 and writes nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cli_run.hpp"

using namespace fopid::test;

TEST(CliSimulate, WritesOneRowPerPeriod) {
  const fs::path out = scratch() / "b2.csv";
  const auto r = run("simulate --controller pid --gains 0.077937,0.026848,0.40557 --duration 2 --step 0.1:1 "
                     "--step 1.5:1.05 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  std::istringstream in(slurp(out));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "t_s,setpoint_pu,terminal_voltage_pu,measured_pu,field_cmd_pu,applied_field_pu");
  int rows = 0;
  double sp_at_1_6 = 0.0, max_lsb_residue = 0.0;
  while (std::getline(in, line)) {
    ++rows;
    std::stringstream ls(line);
    std::string f;
    double cols[6];
    for (double& c : cols) {
      std::getline(ls, f, ',');
      c = std::stod(f);
    }
    if (rows == 1601) sp_at_1_6 = cols[1];
    // The command went through the DBC's field signal (0.001 pu LSB).
    max_lsb_residue = std::max(max_lsb_residue, std::abs(cols[4] * 1000.0 - std::round(cols[4] * 1000.0)));
  }
  EXPECT_EQ(rows, 2000);
  EXPECT_DOUBLE_EQ(sp_at_1_6, 1.05);
  EXPECT_LT(max_lsb_residue, 1e-3);
}

TEST(CliSimulate, BadInputExitsTwoAndWritesNothing) {
  const fs::path out = scratch() / "never.csv";
  const std::string g = " --gains 0.963224,0.359946,0.281638,0.549116,1.830795 --out " + out.string();
  const struct {
    std::string args, names;
  } cases[] = {
      {"simulate --gains 1,2 --out " + out.string(), "--gains"},
      {"simulate --duration 0" + g, "--duration"},
      {"simulate --step 0.1" + g, "--step"},
      {"simulate --step -1:1" + g, "--step"},
      {"simulate --realization q31" + g, "q31"},
      {"simulate --realization q15" + g, "--realization"},
      {"simulate --ts 0" + g, "--ts"},
      {"simulate --ts 0.01 --band 0.01,1000" + g, "Nyquist"},
      {"simulate --field-limits 5,-5" + g, "--field-limits"},
      {"simulate --setpoint-rate -1" + g, "--setpoint-rate"},
      {"simulate --gains 1,1,1,1.5,1.5 --out " + out.string(), "lambda"},
  };
  for (const auto& c : cases) {
    expect_usage_error(c.args, c.names);
    EXPECT_FALSE(fs::exists(out)) << c.args;
  }
}
