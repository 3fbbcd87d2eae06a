#include "host/cli/gains_batch.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <sstream>

#include "host/cli/output_format.hpp"
#include "host/cli/usage_error.hpp"

namespace fopid::cli {

std::vector<BatchRow> parse_gains_batch(const std::string& text, const std::string& path,
                                        const std::vector<std::string>& want) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw UsageError(fmt::format("--batch: '{}' is empty", path));
  if (split_csv_line(line) != want) {
    throw UsageError(fmt::format("--batch: header of '{}' must be '{}'", path, fmt::join(want, ",")));
  }
  std::vector<BatchRow> rows;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto fields = split_csv_line(line);
    BatchRow row;
    row.line_no = line_no;
    row.echoed.resize(want.size());
    for (std::size_t i = 0; i < want.size() && i < fields.size(); ++i) row.echoed[i] = csv_field(fields[i]);
    try {
      for (const auto& f : fields) row.values.push_back(parse_number(f, fmt::format("line {}", line_no)));
    } catch (const UsageError& e) {
      row.values.clear();
      row.error = e.what();
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace fopid::cli
