#pragma once
// One register_<command>(app) per subcommand, each in its own cmd_<command>.cpp. Adding a
// subcommand: declare it here, call it in main.cpp, add the file to host/cli/CMakeLists.txt.
#include <CLI/CLI.hpp>

namespace fopid::cli {

void register_evaluate(CLI::App& app);
void register_tune(CLI::App& app);
void register_study(CLI::App& app);
void register_emit(CLI::App& app);
void register_simulate(CLI::App& app);

}  // namespace fopid::cli
