// The bus enumerations against avr.dbc itself: state names from the VAL_ tables of Cmd_State and
// St_State, fault bits from the St_FaultFlags comment, fault-report causes from the VAL_ table of
// Fr_Cause.
#include "common/can/avr_enums.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace {

namespace avr = fopid::can::avr;

std::string dbc_text() {
  std::ifstream in(std::string(FOPID_SOURCE_DIR) + "/common/can/avr.dbc");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// VAL_ <id> <signal> 3 "FAULT" 2 "RUN" ... ; as value -> name
std::map<int, std::string> value_table(const std::string& dbc, const std::string& signal) {
  std::map<int, std::string> out;
  const std::regex line_re("VAL_ \\d+ " + signal + " ([^;]*);");
  std::smatch m;
  if (!std::regex_search(dbc, m, line_re)) return out;
  const std::string body = m[1];
  const std::regex pair_re(R"re((\d+) "([^"]*)")re");
  for (auto it = std::sregex_iterator(body.begin(), body.end(), pair_re); it != std::sregex_iterator(); ++it) {
    out[std::stoi((*it)[1])] = (*it)[2];
  }
  return out;
}

TEST(AvrEnums, StateNamesAreTheDbcValueTables) {
  const std::string dbc = dbc_text();
  for (const char* signal : {"Cmd_State", "St_State"}) {
    const auto table = value_table(dbc, signal);
    ASSERT_EQ(table.size(), avr::kCtrlStateCount) << signal;
    for (const auto& [value, name] : table) {
      ASSERT_NE(avr::state_name(static_cast<std::uint8_t>(value)), nullptr) << signal << " " << value;
      EXPECT_EQ(name, avr::state_name(static_cast<std::uint8_t>(value))) << signal << " " << value;
    }
  }
  EXPECT_EQ(avr::state_name(avr::kCtrlStateCount), nullptr);
  EXPECT_STREQ(avr::state_name(avr::CtrlState::run), "RUN");
}

TEST(AvrEnums, FaultBitsAreTheOnesTheDbcComments) {
  const std::string dbc = dbc_text();
  std::smatch m;
  ASSERT_TRUE(std::regex_search(dbc, m, std::regex(R"re(CM_ SG_ 320 St_FaultFlags "([^"]*)")re")));
  const std::string comment = m[1];
  int bits = 0;
  const std::regex bit_re(R"(bit(\d))");
  for (auto it = std::sregex_iterator(comment.begin(), comment.end(), bit_re);
       it != std::sregex_iterator(); ++it) {
    EXPECT_EQ(std::stoi((*it)[1]), bits) << "bits are listed in order";
    ++bits;
  }
  EXPECT_EQ(bits, avr::fault::kBitCount);
  std::set<std::string> names;
  for (std::uint8_t b = 0; b < avr::fault::kBitCount; ++b) names.insert(avr::fault_flag_name(b));
  EXPECT_EQ(names.size(), avr::fault::kBitCount) << "distinct names";
  EXPECT_EQ(avr::fault_flag_name(avr::fault::kBitCount), nullptr);
  // The comment's order: timeout, E2E, range, non-finite, overrun, configuration.
  EXPECT_EQ(avr::fault::timeout, 1u << 0);
  EXPECT_EQ(avr::fault::e2e, 1u << 1);
  EXPECT_EQ(avr::fault::out_of_range, 1u << 2);
  EXPECT_EQ(avr::fault::non_finite, 1u << 3);
  EXPECT_EQ(avr::fault::overrun, 1u << 4);
  EXPECT_EQ(avr::fault::invalid_config, 1u << 5);
  EXPECT_NE(comment.find("measurement timeout"), std::string::npos);
}

TEST(AvrEnums, FaultCausesAreTheDbcValueTable) {
  const auto table = value_table(dbc_text(), "Fr_Cause");
  ASSERT_EQ(table.size(), avr::kFaultCauseMax);
  for (const auto& [value, name] : table) {
    ASSERT_NE(avr::fault_cause_name(static_cast<std::uint8_t>(value)), nullptr) << value;
    EXPECT_EQ(name, avr::fault_cause_name(static_cast<std::uint8_t>(value))) << value;
  }
  EXPECT_EQ(avr::fault_cause_name(0), nullptr);
  EXPECT_EQ(avr::fault_cause_name(avr::kFaultCauseMax + 1), nullptr);
  EXPECT_STREQ(avr::fault_cause_name(static_cast<std::uint8_t>(avr::FaultCause::usage_fault)), "USAGE_FAULT");
  EXPECT_STREQ(avr::fault_cause_name(static_cast<std::uint8_t>(avr::FaultCause::clock_bringup)), "CLOCK_BRINGUP");
  EXPECT_STREQ(avr::fault_cause_name(static_cast<std::uint8_t>(avr::FaultCause::can_bringup)), "CAN_BRINGUP");
}

}  // namespace
