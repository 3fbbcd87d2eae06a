#include "host/cli/gains_batch.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <sstream>

#include "host/cli/output_format.hpp"
#include "host/cli/usage_error.hpp"

namespace fopid::cli {

namespace {

bool skipped(const std::string& line) {
  const auto first = line.find_first_not_of(" \t\r");
  return first == std::string::npos || line[first] == '#';
}

}  // namespace

std::vector<BatchRow> parse_gains_batch(const std::string& text, const std::string& path,
                                        const std::vector<std::string>& want) {
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  bool have_header = false;
  while (!have_header && std::getline(in, line)) {
    ++line_no;
    have_header = !skipped(line);
  }
  if (!have_header) throw UsageError(fmt::format("--batch: '{}' is empty", path));
  const auto header = split_csv_line(line);
  std::vector<std::size_t> at;  // the column of each wanted gain
  for (const auto& name : want) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end() || std::find(it + 1, header.end(), name) != header.end()) {
      throw UsageError(fmt::format("--batch: the header of '{}' must name each of {} once", path, fmt::join(want, ",")));
    }
    at.push_back(static_cast<std::size_t>(it - header.begin()));
  }
  std::vector<BatchRow> rows;
  while (std::getline(in, line)) {
    ++line_no;
    if (skipped(line)) continue;
    const auto fields = split_csv_line(line);
    BatchRow row;
    row.line_no = line_no;
    row.echoed.resize(want.size());
    try {
      if (fields.size() != header.size()) {
        throw UsageError(fmt::format("line {}: {} fields, the header has {}", line_no, fields.size(), header.size()));
      }
      for (std::size_t i = 0; i < at.size(); ++i) {
        row.echoed[i] = csv_field(fields[at[i]]);
        row.values.push_back(parse_number(fields[at[i]], fmt::format("line {} {}", line_no, want[i])));
      }
    } catch (const UsageError& e) {
      for (std::size_t i = 0; i < at.size() && at[i] < fields.size(); ++i) row.echoed[i] = csv_field(fields[at[i]]);
      row.values.clear();
      row.error = e.what();
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace fopid::cli
