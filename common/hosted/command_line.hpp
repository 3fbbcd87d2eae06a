#pragma once
// How every program of the toolchain treats its command line: --help (and --version) print to
// stdout and exit 0; a bad argument prints "program: message" and a hint on stderr, nothing on
// stdout, and exits 2. Every number on it follows common/hosted/number_text.hpp.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <optional>

namespace fopid::hosted {

// CLI11 on its own turns "-1" for an unsigned option into 2^64 - 1, clamps 2^64 to the largest
// value, reads "010" as octal 8 and "1e309" as infinity; this puts the number rule in front of its
// conversion for every numeric option of `app` and of all its subcommands, and hands CLI11 the
// rule's reading in canonical form, so that the two cannot disagree. Call it once every option is
// added (parse_command_line does).
void apply_number_rule(CLI::App& app);

// Every option that takes a value and has a default shows it in --help ("[0.001]"), so that no
// program hides what it does when a flag is left out. Call it once every option is added
// (parse_command_line does).
void show_defaults(CLI::App& app);

// nullopt when the program should run; otherwise the exit code to return from main.
inline std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv, const char* program) {
  apply_number_rule(app);
  show_defaults(app);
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
