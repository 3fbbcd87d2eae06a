#pragma once
// An `evaluate --batch` file: a header naming the gains of the controller structure (kp,ki,kd or
// kp,ki,kd,lambda,mu), then one row of gains per line; blank lines are skipped. Only the text is
// read here; what a row's gains give is the evaluator's concern.
#include <string>
#include <vector>

namespace fopid::cli {

struct BatchRow {
  int line_no = 0;
  std::vector<std::string> echoed;  // the row's first header-size cells, CSV-quoted for the output
  std::vector<double> values;       // every cell as a number; empty when `error` is set
  std::string error;                // "line N: ..." for a cell that is not a number
};

// Throws UsageError ("--batch: ...") for an empty text or a header other than `want`.
std::vector<BatchRow> parse_gains_batch(const std::string& text, const std::string& path,
                                        const std::vector<std::string>& want);

}  // namespace fopid::cli
