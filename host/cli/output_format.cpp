#include "host/cli/output_format.hpp"

#include <cmath>
#include <fmt/format.h>

#include "common/hosted/csv_cells.hpp"
#include "common/hosted/number_text.hpp"
#include "host/cli/usage_error.hpp"

namespace fopid::cli {

double parse_number(std::string_view text, std::string_view what) {
  const std::string_view t = hosted::trim_blanks(text);
  if (t.empty()) throw UsageError(fmt::format("{}: empty value", what));
  double v = 0.0;
  if (const std::string why = hosted::real_text_problem(t, v); !why.empty()) {
    throw UsageError(fmt::format("{}: {}", what, why));
  }
  return v;
}

std::vector<double> parse_number_list(std::string_view text, std::string_view what) {
  std::vector<double> out;
  for (const auto& item : split_csv_line(text)) out.push_back(parse_number(item, what));
  return out;
}

std::vector<std::string> split_csv_line(std::string_view line) {
  std::vector<std::string> fields;
  for (const auto cell : hosted::csv_cells(line)) fields.emplace_back(cell);
  return fields;
}

std::string csv_field(std::string_view text) {
  if (text.find_first_of(",\"\n\r") == std::string_view::npos) return std::string(text);
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
  return out;
}

std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{}", v);
}

}  // namespace fopid::cli
