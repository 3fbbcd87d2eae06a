// Processor-in-the-loop image of the MPS2 boards: the real application and runtime, fed a frame
// stream file through semihosting (in=), its transmitted frames written back (out=), and the
// instructions of every control step counted with SysTick under -icount shift=0 (counts=, one
// 32-bit little-endian word per step). The console gets a one-line summary; exit status 0 when
// the run completed and every output was written.
// The fault record of the previous boot, if any, goes out once as AVR_FaultReport and
// AVR_FaultReport2 at t = 0, before the first step, as on the STM32 boards. For the test of that
// path, fault=undef|undef-escalated|bus|can-bringup makes the first boot of a QEMU run fault
// (forced_fault.hpp), and boots=N chains N boots by system reset (SYSRESETREQ after a fault or
// after a finished replay), boot k writing its frames to <out>.<k>.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "common/can/avr_codec.hpp"
#include "common/runtime/controller.hpp"
#include "firmware/board/common/app_instance.hpp"
#include "firmware/board/cortex-m/fault_report.hpp"
#include "firmware/board/cortex-m/startup.hpp"
#include "firmware/board/mps2-common/boot_count.hpp"
#include "firmware/board/mps2-common/forced_fault.hpp"
#include "firmware/board/mps2-common/instruction_counter.hpp"
#include "firmware/board/mps2-common/safe_state.hpp"
#include "firmware/board/mps2-common/semihosting.hpp"
#include "firmware/board/mps2-common/stream_io.hpp"
#include "firmware/board/pil/frame_record.hpp"
#include "firmware/board/pil/replay_hal.hpp"
#include "firmware/board/pil/replay_loop.hpp"

namespace {
namespace sh = fopid::board::semihosting;
namespace pil = fopid::board::pil;
namespace mps2 = fopid::board::mps2;

constexpr std::size_t kInputCapacity = 32768;
constexpr std::size_t kOutputCapacity = 65536;
constexpr std::size_t kStepCapacity = 32768;
constexpr std::uint32_t kTailPeriods = 5;

pil::FrameRecord g_input[kInputCapacity];
pil::FrameRecord g_output[kOutputCapacity];
std::uint32_t g_counts[kStepCapacity];
std::uint32_t g_sorted[kStepCapacity];
char g_cmdline[1024];
char g_in[320];
char g_out[320];
char g_counts_path[320];
char g_fault_name[32];
char g_boots_text[12];
constexpr std::uint32_t kMaxBoots = 9;  // <out>.<k> takes one digit

// Ticks of an empty measurement (two SysTick reads), subtracted from every step.
std::uint32_t g_overhead_ticks = 0;

struct SysTickProbe {
  std::uint32_t t0 = 0;
  void begin() { t0 = mps2::InstructionCounter::now_ticks(); }
  void end(std::size_t step) {
    const std::uint32_t t1 = mps2::InstructionCounter::now_ticks();
    const std::uint32_t ticks = mps2::InstructionCounter::elapsed_ticks(t0, t1);
    const std::uint32_t net = ticks > g_overhead_ticks ? ticks - g_overhead_ticks : 0;
    if (step < kStepCapacity) g_counts[step] = net * mps2::kInstructionsPerTick;
  }
};

// The runtime controller alone (design 0 of the table, no application around it), stepped on the
// control errors of the scenario's measurements against a 1.0 pu reference: the figure to set
// against multiply-accumulates per section and CMSIS-DSP's instructions per stage.
std::uint32_t g_law_counts[kStepCapacity];

template <class R>
struct LawInput;
template <>
struct LawInput<fopid::runtime::Float32> {
  static float from_error(float e) { return e; }
};
template <>
struct LawInput<fopid::runtime::Q31> {
  static std::int32_t from_error(float e) {
    const float x = e / fopid::board::designs::table.error_full_scale * 2147483648.0f;
    if (x >= 2147483647.0f) return INT32_MAX;
    if (x <= -2147483648.0f) return INT32_MIN;
    return static_cast<std::int32_t>(x);
  }
};

std::size_t measure_law(const pil::FrameRecord* input, std::size_t count) {
  using R = fopid::board::Realization;
  static fopid::runtime::Controller<R> law(fopid::board::designs::table.designs[0]);
  static decltype(LawInput<R>::from_error(0.0f)) errors[kStepCapacity];
  std::size_t n = 0;
  for (std::size_t i = 0; i < count && n < kStepCapacity; ++i) {
    fopid::can::avr::Measurement m;
    if (fopid::can::avr::decode(input[i].frame, m) != fopid::can::avr::DecodeStatus::ok) continue;
    errors[n++] = LawInput<R>::from_error(1.0f - m.terminal_voltage_pu);
  }
  volatile decltype(law.step(errors[0])) sink{};
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t t0 = mps2::InstructionCounter::now_ticks();
    sink = law.step(errors[k]);
    const std::uint32_t t1 = mps2::InstructionCounter::now_ticks();
    const std::uint32_t ticks = mps2::InstructionCounter::elapsed_ticks(t0, t1);
    g_law_counts[k] = (ticks > g_overhead_ticks ? ticks - g_overhead_ticks : 0) * mps2::kInstructionsPerTick;
  }
  (void)sink;
  return n;
}

void print_stats(const char* label, const std::uint32_t* values, std::size_t n);

// boots=N: 1..kMaxBoots, decimal; 0 for anything else.
std::uint32_t boots_of(const char* text) {
  if (text[0] < '1' || text[0] > '9' || text[1] != '\0') return 0;
  const auto n = static_cast<std::uint32_t>(text[0] - '0');
  return n <= kMaxBoots ? n : 0;
}

void print_number(const char* label, std::uint32_t value) {
  char buf[12];
  sh::write0(label);
  sh::write0(mps2::decimal(value, buf));
}
}  // namespace

namespace {
void print_stats(const char* label, const std::uint32_t* values, std::size_t n) {
  if (n == 0) return;
  std::copy(values, values + n, g_sorted);
  // Heap sort: no recursion, so the worst-case stack stays a static bound (image_check.py).
  std::make_heap(g_sorted, g_sorted + n);
  std::sort_heap(g_sorted, g_sorted + n);
  sh::write0(label);
  print_number(" min ", g_sorted[0]);
  print_number(" median ", g_sorted[n / 2]);
  print_number(" max ", g_sorted[n - 1]);
}
}  // namespace

extern "C" [[noreturn]] void fopid_board_main() {
  fopid::board::enable_fault_exceptions();
  const std::uint32_t boot = mps2::count_boot();
  // Taken at once and cleared, so the report goes out on this boot only.
  const fopid::board::FaultRecord* const previous_fault = fopid::board::take_previous_fault();
  if (!sh::command_line(g_cmdline, sizeof g_cmdline) ||
      !mps2::command_line_value(g_cmdline, "in", g_in, sizeof g_in) ||
      !mps2::command_line_value(g_cmdline, "out", g_out, sizeof g_out)) {
    sh::write0("fopid-pil: usage: arg=in=<records> arg=out=<records> [arg=counts=<u32 per step>]"
               " [arg=fault=undef|undef-escalated|bus|can-bringup] [arg=boots=1..9]\n");
    sh::exit(2);
  }
  const bool want_counts = mps2::command_line_value(g_cmdline, "counts", g_counts_path, sizeof g_counts_path);
  mps2::ForcedFault fault = mps2::ForcedFault::none;
  if (mps2::command_line_value(g_cmdline, "fault", g_fault_name, sizeof g_fault_name)) {
    fault = mps2::forced_fault_of(g_fault_name);
    if (fault == mps2::ForcedFault::none) {
      sh::write0("fopid-pil: fault= takes undef, undef-escalated, bus or can-bringup\n");
      sh::exit(2);
    }
  }
  std::uint32_t boots = 1;
  if (mps2::command_line_value(g_cmdline, "boots", g_boots_text, sizeof g_boots_text)) {
    boots = boots_of(g_boots_text);
    if (boots == 0) {
      sh::write0("fopid-pil: boots= takes 1..9\n");
      sh::exit(2);
    }
  }
  if (boots > 1) {
    const std::size_t len = std::strlen(g_out);
    if (len + 3 > sizeof g_out) {
      sh::write0("fopid-pil: out= path too long for the boot suffix\n");
      sh::exit(2);
    }
    g_out[len] = '.';
    g_out[len + 1] = static_cast<char>('0' + boot);
    g_out[len + 2] = '\0';
  }
  mps2::reset_on_fault(boot < boots);
  const long n = mps2::load_records(g_in, g_input, kInputCapacity);
  if (n < 0) sh::exit(2);

  pil::ReplayHal hal(g_input, static_cast<std::size_t>(n), g_output, kOutputCapacity);
  static fopid::board::AppInstance app(hal, fopid::board::board_app_config());
  if (previous_fault != nullptr) {
    const fopid::can::avr::FaultReportFrames report = fopid::board::fault_report_frames(*previous_fault);
    hal.can_transmit(report.first);
    hal.can_transmit(report.second);
    sh::write0("fopid-pil: fault report of the previous boot sent\n");
  }
  if (boot == 1) mps2::force_fault(fault);
  const std::uint32_t period_us = fopid::board::board_app_config().period_us;
  if (hal.last_input_time_us() / period_us + kTailPeriods >= kStepCapacity) {
    sh::write0("fopid-pil: scenario longer than the image's step capacity\n");
    sh::exit(2);
  }

  mps2::InstructionCounter::start();
  SysTickProbe probe;
  {
    const std::uint32_t a = mps2::InstructionCounter::now_ticks();
    const std::uint32_t b = mps2::InstructionCounter::now_ticks();
    g_overhead_ticks = mps2::InstructionCounter::elapsed_ticks(a, b);
  }
  const std::size_t steps = pil::run_replay(app, hal, period_us, kTailPeriods, probe);

  if (!mps2::store_records(g_out, g_output, hal.output_count())) {
    sh::write0("fopid-pil: cannot write the output stream\n");
    sh::exit(1);
  }
  if (want_counts && !mps2::store_words(g_counts_path, g_counts, steps)) {
    sh::write0("fopid-pil: cannot write the instruction counts\n");
    sh::exit(1);
  }
  const std::size_t law_steps = measure_law(g_input, static_cast<std::size_t>(n));
  print_number("fopid-pil: steps ", static_cast<std::uint32_t>(steps));
  print_number(" frames_out ", static_cast<std::uint32_t>(hal.output_count()));
  print_stats(" app instructions/step", g_counts, steps);
  print_stats(" controller instructions/step", g_law_counts, law_steps);
  sh::write0("\n");
  if (hal.dropped_transmits() != 0) sh::exit(1);
  if (boot < boots) fopid::board::request_system_reset();
  sh::exit(0);
}
