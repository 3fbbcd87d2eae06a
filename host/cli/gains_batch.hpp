#pragma once
// An `evaluate --batch` file: a header that names each gain of the controller structure (kp,ki,kd
// or kp,ki,kd,lambda,mu) once, in any order and beside any other columns, then one row per line;
// blank lines and lines starting with '#' are skipped. So tune's pareto.csv is a batch file as it
// is. Only the text is read here; what a row's gains give is the evaluator's concern.
#include <string>
#include <vector>

namespace fopid::cli {

struct BatchRow {
  int line_no = 0;
  std::vector<std::string> echoed;  // the row's gain cells in `want` order, CSV-quoted for the output
  std::vector<double> values;       // those cells as numbers; empty when `error` is set
  std::string error;                // "line N ...": a gain that is not a number, a row of another width
};

// Throws UsageError ("--batch: ...") for a text without a header or a header that does not name
// every gain of `want` exactly once.
std::vector<BatchRow> parse_gains_batch(const std::string& text, const std::string& path,
                                        const std::vector<std::string>& want);

}  // namespace fopid::cli
