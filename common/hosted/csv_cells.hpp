#pragma once
// The cells of one line of the toolchain's CSV inputs (pareto.csv, evaluate --batch files): the
// line is split at every comma, since these files quote nothing, and blanks and a CR (a file
// written on Windows) around each cell are dropped.
#include <string_view>
#include <vector>

namespace fopid::hosted {

inline std::string_view trim_blanks(std::string_view s) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

inline std::vector<std::string_view> csv_cells(std::string_view line) {
  std::vector<std::string_view> cells;
  for (std::size_t from = 0;;) {
    const std::size_t comma = line.find(',', from);
    cells.push_back(trim_blanks(line.substr(from, comma == std::string_view::npos ? std::string_view::npos : comma - from)));
    if (comma == std::string_view::npos) return cells;
    from = comma + 1;
  }
}

}  // namespace fopid::hosted
