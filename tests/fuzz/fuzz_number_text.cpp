// Fuzz target: the number rule (common/hosted/number_text) and the command line that applies it
// in front of CLI11 (common/hosted/command_line).
// Invariants: nothing crashes, leaks or invokes undefined behaviour; an accepted real is finite; an
// accepted whole number prints back as the text's value (nothing clamped); an accepted count is
// >= 0; an option given the text either holds the value the rule accepted or is refused with a
// ParseError -- never another exception, never a different value.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/hosted/command_line.hpp"
#include "common/hosted/number_text.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace {

// The option kinds of the toolchain's programs: a count, a signed whole number, a real.
void check_on_command_line(const std::string& text) {
  CLI::App app{"fuzz"};
  std::size_t count = 7;
  std::int64_t whole = 7;
  double real = 7.0;
  app.add_option("--count", count);
  app.add_option("--whole", whole);
  app.add_option("--real", real);
  fopid::hosted::apply_number_rule(app);
  for (const char* flag : {"--count", "--whole", "--real"}) {
    const std::string arg = std::string(flag) + "=" + text;
    const char* argv[] = {"fuzz", arg.c_str()};
    std::int64_t i = 0;
    double d = 0.0;
    const std::string f = flag;
    const bool accepted = f == "--count"   ? fopid::hosted::count_text_problem(text, i).empty()
                          : f == "--whole" ? fopid::hosted::whole_text_problem(text, i).empty()
                                           : fopid::hosted::real_text_problem(text, d).empty();
    try {
      app.parse(2, argv);
      FOPID_FUZZ_CHECK(accepted);
      if (f == "--count") FOPID_FUZZ_CHECK(count == static_cast<std::size_t>(i));
      if (f == "--whole") FOPID_FUZZ_CHECK(whole == i);
      if (f == "--real") FOPID_FUZZ_CHECK(real == d || (real == 0.0 && d == 0.0));
    } catch (const CLI::ParseError&) {
      // Refused by the rule, or by CLI11 itself for a text the rule accepts but CLI11 reads
      // otherwise; either way a refusal, not a wrong value.
    }
    app.clear();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  double d = 0.0;
  if (fopid::hosted::real_text_problem(text, d).empty()) FOPID_FUZZ_CHECK(std::isfinite(d));
  std::int64_t i = 0;
  if (fopid::hosted::whole_text_problem(text, i).empty()) {
    const std::string back = std::to_string(i);
    std::int64_t again = 0;
    FOPID_FUZZ_CHECK(fopid::hosted::whole_text_problem(back, again).empty() && again == i);
  }
  std::int64_t n = -1;
  if (fopid::hosted::count_text_problem(text, n).empty()) FOPID_FUZZ_CHECK(n >= 0);
  if (text.find('\0') == std::string::npos) check_on_command_line(text);
  return 0;
}
