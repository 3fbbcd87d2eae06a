#pragma once
// Runs a shell command for a test and keeps its exit code and output.
#include <string>

namespace fopid::hil::test {

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// `command` is passed to /bin/sh; stdout and stderr are captured through files in `scratch_dir`.
CommandResult run_command(const std::string& command, const std::string& scratch_dir);

std::string read_text(const std::string& path);
void write_text(const std::string& path, const std::string& text);

// fopid-vcan-sandbox (at `sandbox`) on DIR/script.sh with its results in DIR: `options` go after
// the program (--mode qemu), `env` before it (FOPID_QEMU_KERNEL_DIR='...').
CommandResult run_sandboxed(const std::string& sandbox, const std::string& dir, const std::string& options = "",
                            const std::string& env = "");

// A fresh, empty directory under the build tree for one test's results.
std::string fresh_results_dir(const std::string& name);

// fresh_results_dir(name) holding `script` as script.sh, for run_sandboxed.
std::string results_dir_with_script(const std::string& name, const std::string& script);

}  // namespace fopid::hil::test
