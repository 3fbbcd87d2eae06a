#pragma once
// How every program of the toolchain treats its command line: --help (and --version) print to
// stdout and exit 0; a bad argument prints "program: message" and a hint on stderr, nothing on
// stdout, and exits 2. Header-only so that only programs with a command line link CLI11.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <optional>

namespace fopid::hosted {

// nullopt when the program should run; otherwise the exit code to return from main.
inline std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv, const char* program) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::fprintf(stderr, "%s: %s\nRun '%s --help' for the options.\n", program, e.what(), program);
    return 2;
  }
  return std::nullopt;
}

}  // namespace fopid::hosted
