#include "host/cli/output_format.hpp"

#include <cmath>
#include <fmt/format.h>

#include "common/hosted/number_text.hpp"
#include "host/cli/usage_error.hpp"

namespace fopid::cli {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

}  // namespace

double parse_number(std::string_view text, std::string_view what) {
  const std::string_view t = trim(text);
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
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::string_view f =
        line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    fields.emplace_back(trim(f));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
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
