#pragma once
// fopid-ctrl's --help footer: the frames, the timing modes, the exit codes. The two bus-load
// figures are computed from the protocol tables at run time (fmt placeholders).
namespace fopid::board::linux_can {

inline constexpr const char* kCtrlHelpFooter = R"(Frames (classic CAN, 11-bit identifiers, defined in common/can/avr.dbc):
  receives 0x100 AVR_Measurement   5 bytes, every period: terminal voltage, 24 bit, 2^-22 pu
           0x120 AVR_SetPoint      5 bytes, 10 Hz: voltage reference 24 bit, 2^-22 pu, enable bit
           0x130 AVR_DesignSelect  3 bytes, on event: index of a design in the coefficient file
  sends    0x110 AVR_FieldCommand  4 bytes, every step: field voltage 0.001 pu (signed), state
           0x140 AVR_Status        8 bytes, every 10 steps: state, fault flags, frame counters, loop time
           0x141 AVR_Status2       8 bytes, every 100 steps: design, max loop time, error frames, drops
  Every frame: byte 0 CRC-8/SAE-J1850 (poly 0x1D, init 0xFF, xorout 0xFF) over the message's E2E
  data id (2 bytes, low first) and bytes 1..DLC-1; rolling counter 0..15 in bits 8..11. Frames
  with a wrong length, CRC, counter jump or out-of-range value put the controller in FAULT.
  Bus load at 1 kHz on 500 kbit/s: {:.1f} % worst case with stuff bits, {:.1f} % without.

Timing:
  lockstep  one step per received AVR_Measurement; step time k * ts_s (simulated), so runs are
            deterministic; the command for measurement k is sent before measurement k+1 is read.
            With no measurement for --idle-step-ms of wall time one step is taken anyway, so a
            silent plant ends in the measurement-timeout fault. There is no wall clock in a
            step: the loop time reads 0 (St_LoopTimeMax too) and loop-time overruns cannot occur.
  realtime  clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME) on a grid of ts_s; SCHED_FIFO at
            --priority and mlockall when permitted, otherwise a warning; wake-up latency statistics
            (min, mean, p50, p99, max in us; missed releases) in the summary and in --stats.

States: INIT, WAIT_FOR_MEASUREMENT, RUN, FAULT (state numbers 0..3 on the bus).
Exit codes: 0 finished (stop signal, --max-steps or --duration-s), 1 runtime failure (no SocketCAN
in this kernel, bus error), 2 bad arguments or coefficient file.)";

}  // namespace fopid::board::linux_can
