// Fuzz target: the `evaluate --batch` reader (host/cli/gains_batch).
// Invariants: nothing crashes, leaks or invokes undefined behaviour; a file refused as a whole is a
// UsageError with a message; in an accepted file every row echoes one cell per gain, and a row is
// either one finite number per gain or an error naming its line.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "host/cli/gains_batch.hpp"
#include "host/cli/usage_error.hpp"
#include "tests/fuzz/fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::vector<std::string> want = {"kp", "ki", "kd"};
  try {
    for (const auto& row : fopid::cli::parse_gains_batch(text, "fuzz.csv", want)) {
      FOPID_FUZZ_CHECK(row.echoed.size() == want.size());
      FOPID_FUZZ_CHECK(row.line_no >= 2);
      if (row.error.empty()) {
        FOPID_FUZZ_CHECK(row.values.size() == want.size());
        for (const double v : row.values) FOPID_FUZZ_CHECK(std::isfinite(v));
      } else {
        FOPID_FUZZ_CHECK(row.values.empty() && row.error.find("line ") == 0);
      }
    }
  } catch (const fopid::cli::UsageError& e) {
    FOPID_FUZZ_CHECK(e.what()[0] != '\0');
  }
  return 0;
}
