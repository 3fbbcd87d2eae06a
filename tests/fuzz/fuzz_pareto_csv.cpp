// Fuzz target: the front-file reader (host/tune/pareto_csv, what `emit --from` reads).
// Invariants: nothing crashes, leaks or invokes undefined behaviour; bad input is an InputError
// with a message; an accepted table has a header and at least one row, every row as long as it.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/hosted/input_error.hpp"
#include "host/tune/pareto_csv.hpp"
#include "tests/fuzz/fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const fopid::tune::ParetoTable t = fopid::tune::parse_pareto_csv(text, "fuzz.csv");
    FOPID_FUZZ_CHECK(!t.header.empty() && !t.rows.empty());
    for (const auto& row : t.rows) FOPID_FUZZ_CHECK(row.size() == t.header.size());
  } catch (const fopid::hosted::InputError& e) {
    FOPID_FUZZ_CHECK(e.what()[0] != '\0' && e.field() == "front");
  }
  return 0;
}
