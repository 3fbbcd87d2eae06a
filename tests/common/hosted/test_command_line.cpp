// The number rule in front of CLI11: the value an option holds is the rule's reading of the text,
// worked out here by hand (CLI11 alone reads "010" as octal 8 and "-1" as 2^64 - 1).
#include "common/hosted/command_line.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>

namespace {

struct Parsed {
  bool ok;
  std::size_t count;
  std::int64_t whole;
  double real;
};

Parsed parse(const std::string& flag, const std::string& text) {
  CLI::App app{"t"};
  auto* sub = app.add_subcommand("sub");  // the rule reaches subcommands too
  Parsed p{false, 7, 7, 7.0};
  sub->add_option("--count", p.count);
  sub->add_option("--whole", p.whole);
  sub->add_option("--real", p.real);
  fopid::hosted::apply_number_rule(app);
  const std::string arg = flag + "=" + text;
  const char* argv[] = {"t", "sub", arg.c_str()};
  try {
    app.parse(3, argv);
    p.ok = true;
  } catch (const CLI::ParseError&) {
  }
  return p;
}

TEST(CommandLine, LeadingZerosAreDecimalAndHexNeedsItsPrefix) {
  EXPECT_EQ(parse("--count", "010").count, 10u);
  EXPECT_EQ(parse("--whole", "-010").whole, -10);
  EXPECT_EQ(parse("--count", "0x1A5").count, 0x1A5u);
  EXPECT_EQ(parse("--count", "+5").count, 5u);
  EXPECT_EQ(parse("--real", "+0.5").real, 0.5);
  EXPECT_EQ(parse("--real", "010.5").real, 10.5);
}

// CLI11 reads a decimal real through long double and rounds twice; the value must be the correctly
// rounded one, as std::from_chars gives it (found by fuzz_number_text).
TEST(CommandLine, RealsAreCorrectlyRounded) {
  for (const std::string text : {"0368547774775418447440777587370984467444556155", "3.685477747754185e+44", "0.1",
                                 "4.9e-324", "-1e308", "2.2250738585072011e-308"}) {
    double expected = 0.0;
    std::from_chars(text.data(), text.data() + text.size(), expected);
    const Parsed p = parse("--real", text);
    ASSERT_TRUE(p.ok) << text;
    EXPECT_EQ(p.real, expected) << text;
  }
  const Parsed neg_zero = parse("--real", "-0");
  EXPECT_TRUE(neg_zero.ok && neg_zero.real == 0.0 && std::signbit(neg_zero.real));
}

TEST(CommandLine, NoWrapNoClampNoInfinity) {
  EXPECT_FALSE(parse("--count", "-1").ok);
  EXPECT_FALSE(parse("--count", "18446744073709551616").ok);
  EXPECT_FALSE(parse("--count", "18446744073709551615").ok);
  EXPECT_FALSE(parse("--whole", "9223372036854775808").ok);
  EXPECT_FALSE(parse("--real", "1e309").ok);
  EXPECT_FALSE(parse("--real", "inf").ok);
  EXPECT_FALSE(parse("--real", "nan").ok);
  EXPECT_FALSE(parse("--real", "0x1p3").ok);
  const Parsed big = parse("--whole", "9223372036854775807");
  ASSERT_TRUE(big.ok);
  EXPECT_EQ(big.whole, INT64_MAX);
}

}  // namespace
