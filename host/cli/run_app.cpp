#include "host/cli/run_app.hpp"

#include <fmt/format.h>
#include <iostream>
#include <map>
#include <string>

#include "common/hosted/atomic_file.hpp"
#include "host/cli/usage_error.hpp"
#include "host/design/input_error.hpp"

namespace fopid::cli {

namespace {

// The libraries name the field that is wrong; the command line speaks in its own flags.
std::string flag_of(const std::string& field) {
  static const std::map<std::string, std::string> flags{
      {"ts_s", "--ts"}, {"delay_samples", "--delay"}, {"duration_s", "--duration"}, {"name", "--name"}};
  const auto it = flags.find(field);
  return it != flags.end() ? it->second : std::string();
}

}  // namespace

int run_app(CLI::App& app, int argc, char** argv) {
  const std::string name = app.get_name();
  try {
    app.parse(argc, argv);
    return 0;
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e, std::cout, std::cerr);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e, std::cout, std::cerr);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e, std::cout, std::cerr);
  } catch (const CLI::ParseError& e) {
    std::cerr << fmt::format("{}: error: {}\nRun with --help for usage.\n", name, e.what());
    return 2;
  } catch (const UsageError& e) {
    std::cerr << fmt::format("{}: error: {}\n", name, e.what());
    return 2;
  } catch (const design::InputError& e) {
    const std::string flag = flag_of(e.field());
    std::cerr << fmt::format("{}: error: {}{}\n", name, flag.empty() ? "" : flag + ": ", e.what());
    return 2;
  } catch (const hosted::FileError& e) {
    // An output that cannot be written is a bad --out, found before anything was replaced.
    std::cerr << fmt::format("{}: error: {}\n", name, e.what());
    return 2;
  } catch (const std::exception& e) {
    std::cerr << fmt::format("{}: internal error: {}\n", name, e.what());
    return 1;
  }
}

}  // namespace fopid::cli
