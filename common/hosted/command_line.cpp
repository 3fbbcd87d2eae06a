#include "common/hosted/command_line.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>

#include "common/hosted/number_text.hpp"

namespace fopid::hosted {

// transform() puts the rule before the option's own checks (CLI::Range reads the text as CLI11
// does). GCC 12 reports a possible null std::function when CLI11 moves a Validator into place, a
// false positive inside CLI11; this file is compiled without -Wnull-dereference (CMakeLists.txt).
void apply_number_rule(CLI::App& app) {
  const auto whole = [](bool count) {
    return [count](std::string& t) {
      std::int64_t v = 0;
      std::string why = count ? count_text_problem(t, v) : whole_text_problem(t, v);
      if (why.empty()) t = std::to_string(v);
      return why;
    };
  };
  // A real is handed over in hexadecimal, which CLI11's strtold reads exactly; in decimal it reads
  // through long double and rounds twice, 1 ulp off for some values (found by fuzz_number_text).
  const auto real = [](std::string& t) {
    double v = 0.0;
    std::string why = real_text_problem(t, v);
    if (why.empty()) {
      char buf[40];
      const auto r = std::to_chars(buf, buf + sizeof buf, std::fabs(v), std::chars_format::hex);
      t = std::string(std::signbit(v) ? "-0x" : "0x") + std::string(buf, r.ptr);
    }
    return why;
  };
  for (CLI::Option* opt : app.get_options()) {
    const std::string type = opt->get_type_name();
    const auto starts = [&type](const char* prefix) { return type.rfind(prefix, 0) == 0; };
    if (starts("UINT")) {
      opt->transform(CLI::Validator(whole(true), "", "count"));
    } else if (starts("INT")) {
      opt->transform(CLI::Validator(whole(false), "", "whole"));
    } else if (starts("FLOAT")) {
      opt->transform(CLI::Validator(real, "", "real"));
    }
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) apply_number_rule(*sub);
}

void show_defaults(CLI::App& app) {
  for (CLI::Option* opt : app.get_options()) {
    if (opt->get_positional() || opt->get_items_expected_max() == 0 || !opt->get_default_str().empty()) continue;
    opt->capture_default_str();
    // An empty list or text has nothing to show.
    const std::string shown = opt->get_default_str();
    if (shown == "[]" || shown == "{}" || shown == "\"\"") opt->default_str("");
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) show_defaults(*sub);
}

}  // namespace fopid::hosted
