#pragma once
// How every program of the toolchain treats its command line: --help (and --version) print to
// stdout and exit 0; a bad argument prints "program: message" and a hint on stderr, nothing on
// stdout, and exits 2. Every number on it follows common/hosted/number_text.hpp. Header-only so
// that only programs with a command line link CLI11.
#include <CLI/CLI.hpp>

#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>

#include "common/hosted/number_text.hpp"

namespace fopid::hosted {

// CLI11 on its own turns "-1" for an unsigned option into 2^64 - 1, clamps 2^64 to the largest
// value, and reads "1e309" as infinity; this puts the number rule in front of its conversion for
// every numeric option of `app` and of all its subcommands. Call it once every option is added.
inline void apply_number_rule(CLI::App& app) {
  for (CLI::Option* opt : app.get_options()) {
    const std::string type = opt->get_type_name();
    const auto starts = [&type](const char* prefix) { return type.rfind(prefix, 0) == 0; };
    if (starts("UINT")) {
      opt->check(CLI::Validator([](std::string& t) { std::int64_t v = 0; return count_text_problem(t, v); }, "", "count"));
    } else if (starts("INT")) {
      opt->check(CLI::Validator([](std::string& t) { std::int64_t v = 0; return whole_text_problem(t, v); }, "", "whole"));
    } else if (starts("FLOAT")) {
      opt->check(CLI::Validator([](std::string& t) { double v = 0.0; return real_text_problem(t, v); }, "", "real"));
    }
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) apply_number_rule(*sub);
}

// nullopt when the program should run; otherwise the exit code to return from main.
inline std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv, const char* program) {
  apply_number_rule(app);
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
