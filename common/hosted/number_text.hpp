#pragma once
// The one rule for a number given as text, on every command line and in every text field of the
// toolchain (CLI options, --gains lists, CSV cells):
//  - a real number is decimal (an optional leading '+' allowed), complete, and finite: "1e309"
//    (beyond double), "1e-400" (below the smallest denormal), "inf" and "nan" are refused here,
//    not turned into infinity or zero; a denormal such as 4.9e-324 is a number and its meaning is
//    judged by the option's own range;
//  - a whole number is decimal, or hexadecimal after 0x (CAN identifiers: 0x1A5), and fits in a
//    signed 64-bit integer: "-1" stays -1 for the caller to
//    refuse, never 2^64 - 1, and 2^63 or 2^64 are refused, never clamped to 2^63 - 1. A count
//    (unsigned) must also be >= 0.
// Upper bounds of what a number means (a population, a sampling time) are the libraries' concern.
#include <cstdint>
#include <string>
#include <string_view>

namespace fopid::hosted {

// Empty when `text` is a number under the rule (stored in `out`); otherwise why it is not, in
// words that follow the text quoted ("'1e309' is beyond the range of a double").
std::string real_text_problem(std::string_view text, double& out);
std::string whole_text_problem(std::string_view text, std::int64_t& out);
std::string count_text_problem(std::string_view text, std::int64_t& out);

}  // namespace fopid::hosted
