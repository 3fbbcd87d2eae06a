#pragma once
// One register_<command>(app) per subcommand, each in its own cmd_<command>.cpp. Adding a
// subcommand: declare it here, call it in main.cpp, add the file to host/cli/CMakeLists.txt.
#include <CLI/CLI.hpp>

#include <memory>
#include <string>
#include <utility>

namespace fopid::cli {

// A subcommand and the arguments its options fill in; the callback owns them with the app.
template <class Args>
struct Command {
  CLI::App* app;
  std::shared_ptr<Args> args;
};

template <class Args>
Command<Args> add_command(CLI::App& app, const std::string& name, const std::string& description) {
  return {app.add_subcommand(name, description), std::make_shared<Args>()};
}

void register_evaluate(CLI::App& app);
void register_tune(CLI::App& app);
void register_study(CLI::App& app);
void register_emit(CLI::App& app);
void register_simulate(CLI::App& app);

}  // namespace fopid::cli
