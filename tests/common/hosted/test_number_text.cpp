// The number rule at its edges: each value is compared with what the C++ standard or IEEE 754
// says it is (the smallest denormal, 2^63), never with an earlier run.
#include "common/hosted/number_text.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

namespace {

using fopid::hosted::count_text_problem;
using fopid::hosted::real_text_problem;
using fopid::hosted::whole_text_problem;

double real_ok(const std::string& t) {
  double v = -123.0;
  const std::string why = real_text_problem(t, v);
  EXPECT_TRUE(why.empty()) << t << ": " << why;
  return v;
}

std::string real_refused(const std::string& t) {
  double v = -123.0;
  const std::string why = real_text_problem(t, v);
  EXPECT_FALSE(why.empty()) << t;
  EXPECT_EQ(v, -123.0) << t << ": refused text must not change the value";
  return why;
}

TEST(NumberText, RealsWithinDoubleAreNumbers) {
  EXPECT_EQ(real_ok("0"), 0.0);
  const double neg_zero = real_ok("-0");
  EXPECT_EQ(neg_zero, 0.0);
  EXPECT_TRUE(std::signbit(neg_zero));
  EXPECT_EQ(real_ok("+1.5"), 1.5);
  EXPECT_EQ(real_ok("-1e308"), -1e308);
  EXPECT_EQ(real_ok("1e308"), 1e308);
  EXPECT_EQ(real_ok("4.9406564584124654e-324"), std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(real_ok("3e-2"), 0.03);
}

TEST(NumberText, RealsOutsideDoubleOrNotFiniteAreRefused) {
  EXPECT_NE(real_refused("1e309").find("beyond the range"), std::string::npos);
  EXPECT_NE(real_refused("-1e309").find("beyond the range"), std::string::npos);
  EXPECT_NE(real_refused("1e-400").find("beyond the range"), std::string::npos);
  EXPECT_NE(real_refused("inf").find("not a finite number"), std::string::npos);
  EXPECT_NE(real_refused("-inf").find("not a finite number"), std::string::npos);
  EXPECT_NE(real_refused("nan").find("not a finite number"), std::string::npos);
  for (const char* t : {"", "x", "1.5x", "0x1p3", " 5", "5 ", "+", "+-5", "1,5", "--1"}) {
    EXPECT_NE(real_refused(t).find("is not a number"), std::string::npos) << t;
  }
}

TEST(NumberText, HugeTextIsNamedNotEchoed) {
  const std::string big(100 * 1024, '9');
  const std::string why = real_refused(big);
  EXPECT_LT(why.size(), 200u);
  std::int64_t v = 0;
  EXPECT_LT(whole_text_problem(big, v).size(), 200u);
}

TEST(NumberText, WholeNumbersFitInSigned64Bits) {
  std::int64_t v = 7;
  EXPECT_EQ(whole_text_problem("-1", v), "");
  EXPECT_EQ(v, -1);
  EXPECT_EQ(whole_text_problem("9223372036854775807", v), "");  // 2^63 - 1
  EXPECT_EQ(v, std::numeric_limits<std::int64_t>::max());
  EXPECT_EQ(whole_text_problem("-9223372036854775808", v), "");
  EXPECT_EQ(v, std::numeric_limits<std::int64_t>::min());
  v = 7;
  EXPECT_NE(whole_text_problem("9223372036854775808", v).find("beyond the range"), std::string::npos);  // 2^63
  EXPECT_NE(whole_text_problem("18446744073709551616", v).find("beyond the range"), std::string::npos);  // 2^64
  EXPECT_EQ(whole_text_problem("0x1A5", v), "");  // a CAN identifier
  EXPECT_EQ(v, 0x1A5);
  EXPECT_EQ(whole_text_problem("0x7fffffffffffffff", v), "");
  EXPECT_EQ(v, std::numeric_limits<std::int64_t>::max());
  EXPECT_NE(whole_text_problem("0x8000000000000000", v).find("beyond the range"), std::string::npos);
  v = 7;
  for (const char* t : {"5.0", "1e3", "0x", "0x-5", "0xg", " 5", "", "inf", "nan", "4.9e-324"}) {
    EXPECT_NE(whole_text_problem(t, v).find("not a whole number"), std::string::npos) << t;
  }
  EXPECT_EQ(v, 7) << "refused text must not change the value";
}

TEST(NumberText, CountsAreNonNegative) {
  std::int64_t v = 7;
  EXPECT_EQ(count_text_problem("0", v), "");
  EXPECT_EQ(v, 0);
  EXPECT_EQ(count_text_problem("-0", v), "");
  EXPECT_EQ(v, 0);
  v = 7;
  EXPECT_NE(count_text_problem("-1", v).find("negative"), std::string::npos);
  EXPECT_NE(count_text_problem("18446744073709551615", v).find("beyond the range"), std::string::npos);  // 2^64 - 1
  EXPECT_EQ(v, 7);
}

}  // namespace
