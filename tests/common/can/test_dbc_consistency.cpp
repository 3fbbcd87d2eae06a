// common/can/avr.dbc is the single source of truth: the constexpr tables of the codec must agree
// with it field by field. The checker is shown to fail on altered copies of the DBC, so that a
// signal changed on one side cannot silently diverge from the other.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "common/can/avr_messages.hpp"
#include "tests/common/can/dbc_reader.hpp"

namespace {

using namespace fopid::can;
using fopid::can::test::compare_with_tables;
using fopid::can::test::parse_dbc;

std::string dbc_text() {
  std::ifstream in(std::string(FOPID_SOURCE_DIR) + "/common/can/avr.dbc");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << "alteration target not found: " << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x + "\n";
  return s;
}

std::vector<std::string> diffs_of(const std::string& text) {
  return compare_with_tables(parse_dbc(text), avr::kAllMessages, avr::kMessageCount);
}

TEST(DbcConsistency, RepositoryDbcMatchesCodecTables) {
  const auto text = dbc_text();
  ASSERT_FALSE(text.empty());
  const auto dbc = parse_dbc(text);
  EXPECT_EQ(dbc.messages.size(), 8u);
  const auto d = compare_with_tables(dbc, avr::kAllMessages, avr::kMessageCount);
  EXPECT_TRUE(d.empty()) << joined(d);
}

struct Alteration {
  const char* what;
  const char* from;
  const char* to;
  const char* expected_in_report;
};

TEST(DbcConsistency, AlteredCopiesOfTheDbcAreRejected) {
  const Alteration cases[] = {
      {"factor", "16|24@1+ (2.384185791015625E-007,0) [0|3] \"pu\" CTRL\n\nBO_ 272",
       "16|24@1+ (0.0001,0) [0|3] \"pu\" CTRL\n\nBO_ 272", "Meas_TerminalVoltage: factor"},
      {"offset", "(0.001,0) [-30|30]", "(0.001,-1) [-30|30]", "Cmd_FieldVoltage: offset"},
      {"start bit", "St_LoopTime : 56|8", "St_LoopTime : 48|8", "St_LoopTime: start bit"},
      {"length", "Ds_DesignIndex : 16|8", "Ds_DesignIndex : 16|7", "Ds_DesignIndex: length"},
      {"sign", "Cmd_FieldVoltage : 16|16@1-", "Cmd_FieldVoltage : 16|16@1+", "Cmd_FieldVoltage: signedness"},
      {"byte order", "Sp_VoltageRef : 16|24@1+", "Sp_VoltageRef : 16|24@0+", "Sp_VoltageRef: DBC says big-endian"},
      {"range", "[0|1020]", "[0|1000]", "St_LoopTime: maximum"},
      {"voltage length", "Sp_VoltageRef : 16|24", "Sp_VoltageRef : 16|16", "Sp_VoltageRef: length"},
      {"dlc", "BO_ 304 AVR_DesignSelect: 3 OPER", "BO_ 304 AVR_DesignSelect: 4 OPER", "AVR_DesignSelect: DLC"},
      {"identifier", "BO_ 321 AVR_Status2:", "BO_ 322 AVR_Status2:", "AVR_Status2: message missing"},
      {"transmitter", "BO_ 288 AVR_SetPoint: 5 OPER", "BO_ 288 AVR_SetPoint: 5 PLANT", "AVR_SetPoint: transmitter"},
      {"receiver", "Meas_Counter : 8|4@1+ (1,0) [0|15] \"\" CTRL", "Meas_Counter : 8|4@1+ (1,0) [0|15] \"\" EXC",
       "Meas_Counter: receivers"},
      {"cycle time", "BA_ \"GenMsgCycleTime\" BO_ 256 1;", "BA_ \"GenMsgCycleTime\" BO_ 256 2;",
       "AVR_Measurement: GenMsgCycleTime"},
      {"data id", "BA_ \"E2E_DataID\" BO_ 272 4354;", "BA_ \"E2E_DataID\" BO_ 272 4355;", "AVR_FieldCommand: E2E_DataID"},
      {"unit", "[0|65535] \"us\"", "[0|65535] \"ms\"", "S2_LoopTimeMax: unit"},
      {"removed signal", " SG_ S2_Timeouts : 56|8@1+ (1,0) [0|255] \"\" OPER\n", "", "S2_Timeouts: signal missing"},
      {"extra signal", " SG_ Ds_DesignIndex : 16|8@1+ (1,0) [0|15] \"\" CTRL\n",
       " SG_ Ds_DesignIndex : 16|8@1+ (1,0) [0|15] \"\" CTRL\n SG_ Ds_Spare : 24|8@1+ (1,0) [0|255] \"\" CTRL\n",
       "Ds_Spare: signal in the DBC but not in code"},
      {"renamed signal", "St_Overruns", "St_Overrun", "St_Overruns: signal missing"},
      {"32-bit length", "Fr_PC : 16|32", "Fr_PC : 16|31", "Fr_PC: length"},
      {"cause range", "Fr_Cause : 12|4@1+ (1,0) [1|8]", "Fr_Cause : 12|4@1+ (1,0) [0|8]", "Fr_Cause: minimum"},
      {"report data id", "BA_ \"E2E_DataID\" BO_ 337 4360;", "BA_ \"E2E_DataID\" BO_ 337 4359;",
       "AVR_FaultReport2: E2E_DataID"},
  };
  const std::string original = dbc_text();
  for (const auto& c : cases) {
    const auto d = diffs_of(replaced(original, c.from, c.to));
    ASSERT_FALSE(d.empty()) << "alteration of " << c.what << " went unnoticed";
    EXPECT_NE(joined(d).find(c.expected_in_report), std::string::npos)
        << c.what << ": report does not name the change:\n" << joined(d);
  }
}

TEST(DbcConsistency, ExtraMessageInDbcIsRejected) {
  const std::string extra = "BO_ 400 AVR_Extra: 2 OPER\n SG_ Ex_A : 0|8@1+ (1,0) [0|255] \"\" CTRL\n\n";
  const auto d = diffs_of(replaced(dbc_text(), "BO_ 256 ", extra + "BO_ 256 "));
  EXPECT_NE(joined(d).find("AVR_Extra: message in the DBC but not in code"), std::string::npos) << joined(d);
}

TEST(DbcConsistency, MalformedSignalLineIsASyntaxError) {
  EXPECT_THROW(parse_dbc(replaced(dbc_text(), "Meas_CRC : 0|8@1+", "Meas_CRC : 0|8@1x")), std::runtime_error);
}

}  // namespace
