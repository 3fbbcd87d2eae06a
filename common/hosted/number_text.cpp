#include "common/hosted/number_text.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <system_error>

namespace fopid::hosted {

namespace {

std::string quoted(std::string_view text) {
  constexpr std::size_t kShown = 40;  // a 100 kB argument is named, not echoed
  std::string s = "'";
  s += text.substr(0, kShown);
  if (text.size() > kShown) s += "...";
  return s + "'";
}

}  // namespace

std::string real_text_problem(std::string_view text, double& out) {
  const char* first = text.data();
  const char* const last = text.data() + text.size();
  if (first != last && *first == '+' && last - first > 1 && *(first + 1) != '-') ++first;
  double v = 0.0;
  const auto [end, ec] = std::from_chars(first, last, v, std::chars_format::general);
  if (text.empty() || end != last || ec == std::errc::invalid_argument) {
    return quoted(text) + " is not a number";
  }
  if (ec == std::errc::result_out_of_range) {
    return quoted(text) + " is beyond the range of a double (magnitude 4.9e-324 to 1.8e308, or 0)";
  }
  if (!std::isfinite(v)) return quoted(text) + " is not a finite number";
  out = v;
  return {};
}

std::string whole_text_problem(std::string_view text, std::int64_t& out) {
  const char* first = text.data();
  const char* const last = text.data() + text.size();
  if (first != last && *first == '+' && last - first > 1 && *(first + 1) != '-') ++first;
  // Hexadecimal with 0x, as CAN identifiers are written; no sign then.
  const bool hex = last - first > 2 && first[0] == '0' && (first[1] == 'x' || first[1] == 'X');
  if (hex) {
    first += 2;
    if (std::isxdigit(static_cast<unsigned char>(*first)) == 0) return quoted(text) + " is not a whole number";
  }
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(first, last, v, hex ? 16 : 10);
  if (text.empty() || end != last || ec == std::errc::invalid_argument) {
    return quoted(text) + " is not a whole number";
  }
  if (ec == std::errc::result_out_of_range) {
    return quoted(text) + " is beyond the range of a signed 64-bit integer (-2^63 to 2^63 - 1)";
  }
  out = v;
  return {};
}

std::string count_text_problem(std::string_view text, std::int64_t& out) {
  std::int64_t v = 0;
  if (std::string why = whole_text_problem(text, v); !why.empty()) return why;
  if (v < 0) return quoted(text) + " is negative; a count is >= 0";
  out = v;
  return {};
}

}  // namespace fopid::hosted
