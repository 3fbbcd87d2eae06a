#include "host/cli/run_app.hpp"

#include <fmt/format.h>
#include <iostream>
#include <string>

#include "common/hosted/atomic_file.hpp"
#include "common/hosted/command_line.hpp"
#include "host/cli/field_flags.hpp"
#include "host/cli/usage_error.hpp"
#include "host/design/input_error.hpp"

namespace fopid::cli {

int run_app(CLI::App& app, int argc, char** argv) {
  const std::string name = app.get_name();
  hosted::apply_number_rule(app);
  hosted::show_defaults(app);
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
    std::cerr << fmt::format("{}: error: {}\n", name, in_flag_terms(e));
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
