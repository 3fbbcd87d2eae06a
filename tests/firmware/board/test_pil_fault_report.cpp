// The fault record across a reset, in QEMU: the first boot of a run faults on purpose (arg
// fault=: an undefined instruction as UsageFault and escalated to HardFault, a read where no
// device answers, a failed CAN bring-up), the record is kept in .noinit and the PIL safe state
// resets the system (SYSRESETREQ, as the watchdog would); the second boot must send
// AVR_FaultReport and AVR_FaultReport2 before its first control step, and a third boot, reset
// after a clean run, must send neither. The fields are checked against facts the firmware does
// not supply: the cause code of the fault kind, the faulting function's address range and the
// instruction at the reported PC from the ELF (arm-none-eabi-nm, -objdump), and the CFSR/HFSR
// bits the ARMv7-M ARM (DDI 0403E B3.2.15, B3.2.16) defines for that fault.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <ostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "common/can/avr_codec.hpp"
#include "common/can/avr_enums.hpp"
#include "common/can/avr_messages.hpp"
#include "common/can/fault_report.hpp"
#include "firmware/board/pil/frame_record.hpp"
#include "tests/firmware/board/qemu_run.hpp"

namespace avr = fopid::can::avr;
namespace pil = fopid::board::pil;
namespace fs = std::filesystem;

namespace {

constexpr std::uint32_t kUndefInstr = 1u << 16;  // CFSR.UNDEFINSTR (UFSR bit 0)
constexpr std::uint32_t kPreciseErr = 1u << 9;   // CFSR.PRECISERR (BFSR bit 1)
constexpr std::uint32_t kBfarValid = 1u << 15;   // CFSR.BFARVALID (BFSR bit 7)
constexpr std::uint32_t kHfsrForced = 1u << 30;  // HFSR.FORCED
constexpr const char* kForceFault = "_ZN5fopid5board4mps211force_faultENS1_11ForcedFaultE";

std::string shell_output(const std::string& cmd) {
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> p(::popen(cmd.c_str(), "r"), ::pclose);
  if (!p) return out;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), p.get())) > 0) out.append(buf.data(), n);
  return out;
}

struct Symbol {
  std::uint32_t address = 0;
  std::uint32_t size = 0;
  bool found = false;
};

// From the image's symbol table: `nm -S` prints address, size, type, name.
Symbol symbol(const std::string& elf, const std::string& name) {
  std::istringstream lines(shell_output(std::string(FOPID_ARM_NM) + " -S --defined-only '" + elf + "'"));
  std::string line;
  Symbol s;
  while (std::getline(lines, line)) {
    std::istringstream f(line);
    std::string addr, size, type, sym;
    if (!(f >> addr >> size >> type >> sym) || sym != name) continue;
    s.address = static_cast<std::uint32_t>(std::stoul(addr, nullptr, 16)) & ~1u;  // Thumb bit
    s.size = static_cast<std::uint32_t>(std::stoul(size, nullptr, 16));
    s.found = true;
  }
  return s;
}

bool inside(const Symbol& s, std::uint32_t address) {
  return s.found && address >= s.address && address < s.address + s.size;
}

// The disassembly of the instruction of `bytes` at address.
std::string instruction_at(const std::string& elf, std::uint32_t address, std::uint32_t bytes = 2) {
  char range[64];
  std::snprintf(range, sizeof range, " --start-address=0x%x --stop-address=0x%x", address, address + bytes);
  return shell_output(std::string(FOPID_ARM_OBJDUMP) + " -d" + range + " '" + elf + "'");
}

std::vector<pil::FrameRecord> load(const fs::path& path) {
  const std::vector<char> bytes = fopid::test::read_file(path);
  std::vector<pil::FrameRecord> out(bytes.size() / pil::kRecordBytes);
  for (std::size_t i = 0; i < out.size(); ++i) {
    EXPECT_TRUE(pil::decode_record(reinterpret_cast<const std::uint8_t*>(bytes.data()) + i * pil::kRecordBytes, out[i]));
  }
  return out;
}

bool is_report(const pil::FrameRecord& r) {
  return r.frame.id == avr::kFaultReport.id || r.frame.id == avr::kFaultReport2.id;
}

bool same(const pil::FrameRecord& a, const pil::FrameRecord& b) {
  if (a.time_us != b.time_us || a.frame.id != b.frame.id || a.frame.dlc != b.frame.dlc) return false;
  for (std::size_t k = 0; k < 8; ++k) {
    if (a.frame.data[k] != b.frame.data[k]) return false;
  }
  return true;
}

struct Case {
  const char* board;
  const char* image;
  const char* fault;          // fault= argument
  avr::FaultCause cause;      // what the handler must record
  std::uint32_t cfsr;         // the whole CFSR: the first fault of the run, nothing else sticky
  std::uint32_t hfsr;
  const char* console_name;   // the safe state's line
  // Exception: the function PC lies in, the mnemonic at PC; LR's call goes to that function from
  // force_fault. Bring-up failure (nullptr): PC is the return address of a call to fail_bringup
  // in force_fault, LR 0.
  const char* faulting_function;
  const char* instruction;
};

// The 4-byte BL before a return address (Thumb bit set): inside `caller`, calling `callee`.
void expect_call_before(const std::string& elf, std::uint32_t return_address, const char* caller,
                        const std::string& callee) {
  EXPECT_EQ(return_address & 1u, 1u) << std::hex << "0x" << return_address;
  const std::uint32_t call = (return_address & ~1u) - 4u;
  EXPECT_TRUE(inside(symbol(elf, caller), call)) << std::hex << "0x" << return_address;
  const std::string text = instruction_at(elf, call, 4);
  EXPECT_NE(text.find("bl\t"), std::string::npos) << text;
  EXPECT_NE(text.find(callee), std::string::npos) << text;
}

void PrintTo(const Case& c, std::ostream* os) { *os << c.image << " fault=" << c.fault; }

class PilFaultReport : public ::testing::TestWithParam<Case> {};

TEST_P(PilFaultReport, RecordGoesOutOnceAfterTheReset) {
  const Case c = GetParam();
  const std::string elf = fopid::test::image_path(c.board, c.image);
  ASSERT_TRUE(fs::exists(elf)) << elf;
  const fs::path dir = fs::temp_directory_path() /
                       ("fopid_pil_fault_" + std::string(c.image) + "_" + c.fault + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);

  // 50 ms of a steady 1.0 pu measurement: the application reaches WAIT and sends its commands.
  {
    std::ofstream f(dir / "in.bin", std::ios::binary);
    for (std::uint32_t k = 0; k < 50; ++k) {
      pil::FrameRecord r;
      r.time_us = k * 1000u;
      r.frame = avr::encode(avr::Measurement{1.0f}, static_cast<std::uint8_t>(k));
      std::uint8_t b[pil::kRecordBytes];
      pil::encode_record(r, b);
      f.write(reinterpret_cast<const char*>(b), sizeof b);
    }
  }
  const std::string out = (dir / "out.bin").string();
  const auto result = fopid::test::run_qemu(
      c.board, elf, {"in=" + (dir / "in.bin").string(), "out=" + out, std::string("fault=") + c.fault, "boots=3"});
  ASSERT_EQ(result.exit_status, 0) << result.console;

  // Boot 1 faulted and reset; boot 2 reported; boot 3 did not.
  const std::string fault_line = std::string("fopid: fault, safe state: ") + c.console_name + ", system reset\n";
  EXPECT_EQ(result.console.find(fault_line), result.console.rfind(fault_line)) << result.console;
  EXPECT_NE(result.console.find(fault_line), std::string::npos) << result.console;
  const std::string sent = "fault report of the previous boot sent";
  EXPECT_NE(result.console.find(sent), std::string::npos) << result.console;
  EXPECT_EQ(result.console.find(sent), result.console.rfind(sent)) << result.console;
  EXPECT_FALSE(fs::exists(out + ".1")) << "the faulting boot never reached the end of its replay";

  const auto second = load(out + ".2");
  const auto third = load(out + ".3");
  ASSERT_GE(second.size(), 2u);
  ASSERT_FALSE(third.empty());

  // The report: the first two frames of the boot, at t = 0, in DBC order, and nowhere else.
  EXPECT_EQ(second[0].frame.id, avr::kFaultReport.id);
  EXPECT_EQ(second[1].frame.id, avr::kFaultReport2.id);
  EXPECT_EQ(second[0].time_us, 0u);
  EXPECT_EQ(second[1].time_us, 0u);
  for (std::size_t i = 2; i < second.size(); ++i) EXPECT_FALSE(is_report(second[i])) << "boot 2, frame " << i;
  for (std::size_t i = 0; i < third.size(); ++i) EXPECT_FALSE(is_report(third[i])) << "boot 3, frame " << i;

  avr::BootFault report;
  ASSERT_EQ(avr::decode(second[0].frame, second[1].frame, report), avr::DecodeStatus::ok);
  EXPECT_EQ(report.cause, static_cast<std::uint8_t>(c.cause));
  EXPECT_EQ(report.cfsr, c.cfsr);
  EXPECT_EQ(report.hfsr, c.hfsr);
  if (c.faulting_function != nullptr) {
    const Symbol faulting = symbol(elf, c.faulting_function);
    ASSERT_TRUE(faulting.found) << c.faulting_function;
    EXPECT_TRUE(inside(faulting, report.pc)) << std::hex << "PC 0x" << report.pc << " outside 0x" << faulting.address
                                             << "+0x" << faulting.size;
    const std::string text = instruction_at(elf, report.pc);
    EXPECT_NE(text.find(std::string("\t") + c.instruction), std::string::npos) << text;
    // The callee never returns, so the call may be force_fault's last instruction and LR point
    // just past it; the BL before LR is what must lie inside.
    expect_call_before(elf, report.lr, kForceFault, std::string("<") + c.faulting_function + ">");
  } else {
    expect_call_before(elf, report.pc, kForceFault, "fail_bringup");
    EXPECT_EQ(report.lr, 0u);
  }

  // Apart from the report, the boots after the reset ran the same application on the same input.
  ASSERT_EQ(second.size() - 2, third.size());
  for (std::size_t i = 0; i < third.size(); ++i) EXPECT_TRUE(same(second[i + 2], third[i])) << "frame " << i;
  fs::remove_all(dir);
}

std::string case_name(const ::testing::TestParamInfo<Case>& p) {
  std::string n = std::string(p.param.board) + "_" + p.param.fault;
  for (char& ch : n) {
    if (ch == '-') ch = '_';
  }
  return n;
}

constexpr const char* kUdf = "fopid_pil_undefined_instruction";
constexpr const char* kLoad = "fopid_pil_bus_error_read";

// The same four faults on both boards (float32 M4F and Q31 M3 images).
std::vector<Case> every_fault_on_both_boards() {
  const Case faults[] = {
      {nullptr, nullptr, "undef", avr::FaultCause::usage_fault, kUndefInstr, 0u, "UsageFault", kUdf, "udf"},
      {nullptr, nullptr, "undef-escalated", avr::FaultCause::hard_fault, kUndefInstr, kHfsrForced, "HardFault", kUdf,
       "udf"},
      {nullptr, nullptr, "bus", avr::FaultCause::bus_fault, kPreciseErr | kBfarValid, 0u, "BusFault", kLoad, "ldr"},
      {nullptr, nullptr, "can-bringup", avr::FaultCause::can_bringup, 0u, 0u, "CAN bring-up", nullptr, nullptr},
  };
  const std::pair<const char*, const char*> boards[] = {{"mps2-an386", "mps2-an386-pil-b1_n5_f32"},
                                                        {"mps2-an385", "mps2-an385-pil-b1_n5_q31"}};
  std::vector<Case> out;
  for (const auto& [board, image] : boards) {
    for (Case c : faults) {
      c.board = board;
      c.image = image;
      out.push_back(c);
    }
  }
  return out;
}

INSTANTIATE_TEST_SUITE_P(Mps2, PilFaultReport, ::testing::ValuesIn(every_fault_on_both_boards()), case_name);

}  // namespace
