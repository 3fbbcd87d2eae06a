// One name table per enumeration: a value's name parses back to the value, and an unknown name
// is an input error naming the field and the names it could have been.
#include "host/design/enum_names.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

enum class Colour { red, green };
constexpr fopid::design::EnumNames<Colour, 2> kColours{{{{Colour::red, "red"}, {Colour::green, "green"}}}};

TEST(EnumNames, NameAndParseAgree) {
  for (const auto c : {Colour::red, Colour::green}) EXPECT_EQ(kColours.parse(kColours.name(c), "colour"), c);
  EXPECT_STREQ(kColours.name(Colour::green), "green");
}

TEST(EnumNames, UnknownNameNamesTheFieldAndTheChoices) {
  try {
    kColours.parse("blue", "colour");
    FAIL() << "blue was accepted";
  } catch (const fopid::design::InputError& e) {
    EXPECT_EQ(e.field(), "colour");
    EXPECT_EQ(std::string(e.what()), "unknown `colour` 'blue' (expected red, green)");
  }
}

}  // namespace
