#pragma once
// Runs the built fopid-tune binary the way a user's shell does, capturing exit code, stdout and
// stderr separately: the CLI tests assert on all three (exit 2, empty stdout, named problem).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <initializer_list>
#include <string>
#include <vector>

#include "common/hosted/text_file.hpp"
#include "tests/common/hosted/scratch_dir.hpp"

namespace fopid::test {

namespace fs = std::filesystem;

struct CliRun {
  int code;
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) { return hosted::read_text_file(p).value_or(""); }

inline std::filesystem::path scratch() { return process_scratch("fopid_cli_test"); }

inline CliRun run(const std::string& args) {
  const auto d = scratch();
  const std::string cmd = std::string(FOPID_BINARY_DIR) + "/bin/fopid-tune " + args + " >" + (d / "stdout").string() +
                          " 2>" + (d / "stderr").string();
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(d / "stdout"), slurp(d / "stderr")};
}

// Each command line in turn; the caller asserts on the results.
inline std::vector<CliRun> run_each(std::initializer_list<std::string> args) {
  std::vector<CliRun> runs;
  for (const auto& a : args) runs.push_back(run(a));
  return runs;
}

// A bad command line: exit 2, nothing on stdout, and `names` (the flag or the problem) on stderr.
inline void expect_usage_error(const std::string& args, const std::string& names) {
  const CliRun r = run(args);
  EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
  EXPECT_TRUE(r.out.empty()) << args << " printed: " << r.out;
  EXPECT_NE(r.err.find(names), std::string::npos) << args << " said: " << r.err;
}

// The comma-separated fields of one CSV line (no quoting: the tool's own CSV files).
inline std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> cols;
  std::stringstream ls(line);
  std::string f;
  while (std::getline(ls, f, ',')) cols.push_back(f);
  return cols;
}

// The data rows of a CSV text: its '#' comment lines and its header skipped.
inline std::vector<std::string> csv_rows(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line) && line.rfind('#', 0) == 0) {
  }
  std::vector<std::string> rows;
  while (std::getline(in, line)) {
    if (line.rfind('#', 0) != 0) rows.push_back(line);
  }
  return rows;
}

// A front file as the tuner writes one, for `emit --from`.
inline fs::path write_front(const std::string& name, const std::string& csv) {
  const fs::path p = scratch() / name;
  std::ofstream(p) << csv;
  return p;
}

}  // namespace fopid::test
