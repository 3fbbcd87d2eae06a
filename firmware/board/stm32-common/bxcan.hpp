#pragma once
// Register-level driver of ST's bxCAN (CAN1 of STM32F1 and STM32F4: the same cell). Received data
// frames are drained from FIFO 0 by the RX0 interrupt into a ring, so the control step never
// waits on the bus and a burst of up to RxQueues::kDataRing frames between two steps is not lost
// in the 3-deep hardware FIFO. Errors (bus-off, passive, warning, last error code) are reported
// as error frames, like SocketCAN error frames, through a second ring that only the
// status-change interrupt fills: the two interrupts preempt each other (rx_queues.hpp).
#include <cstddef>
#include <cstdint>

#include "common/can/frame.hpp"
#include "firmware/board/stm32-common/bxcan_filters.hpp"
#include "firmware/board/stm32-common/bxcan_timing.hpp"
#include "firmware/board/stm32-common/rx_queues.hpp"

namespace fopid::board::bxcan {

// Register offsets, RM0090 section 32.9.5 "bxCAN register map" (= RM0008 section 24.9.5).
namespace reg {
inline constexpr std::uintptr_t kMcr = 0x000;
inline constexpr std::uintptr_t kMsr = 0x004;
inline constexpr std::uintptr_t kTsr = 0x008;
inline constexpr std::uintptr_t kRf0r = 0x00C;
inline constexpr std::uintptr_t kIer = 0x014;
inline constexpr std::uintptr_t kEsr = 0x018;
inline constexpr std::uintptr_t kBtr = 0x01C;
inline constexpr std::uintptr_t kTi0r = 0x180;  // TX mailbox 0; mailboxes 0x10 apart
inline constexpr std::uintptr_t kTdt0r = 0x184;
inline constexpr std::uintptr_t kTdl0r = 0x188;
inline constexpr std::uintptr_t kTdh0r = 0x18C;
inline constexpr std::uintptr_t kRi0r = 0x1B0;  // RX FIFO 0 output mailbox
inline constexpr std::uintptr_t kRdt0r = 0x1B4;
inline constexpr std::uintptr_t kRdl0r = 0x1B8;
inline constexpr std::uintptr_t kRdh0r = 0x1BC;
inline constexpr std::uintptr_t kFmr = 0x200;
inline constexpr std::uintptr_t kFm1r = 0x204;
inline constexpr std::uintptr_t kFs1r = 0x20C;
inline constexpr std::uintptr_t kFfa1r = 0x214;
inline constexpr std::uintptr_t kFa1r = 0x21C;
inline constexpr std::uintptr_t kF0r1 = 0x240;  // filter bank 0 register 1; banks 8 bytes apart
}  // namespace reg

// Bits, RM0090 sections 32.9.2 (control and status) and 32.9.3 (mailbox registers).
namespace bit {
inline constexpr std::uint32_t kMcrInrq = 1u << 0;
inline constexpr std::uint32_t kMcrSleep = 1u << 1;
inline constexpr std::uint32_t kMcrTxfp = 1u << 2;   // transmit in request order
inline constexpr std::uint32_t kMcrAbom = 1u << 6;   // automatic bus-off recovery
inline constexpr std::uint32_t kMsrInak = 1u << 0;
inline constexpr std::uint32_t kMsrSlak = 1u << 1;
inline constexpr std::uint32_t kTsrTme0 = 1u << 26;
inline constexpr std::uint32_t kRf0rFmpMask = 0x3u;
inline constexpr std::uint32_t kRf0rFull = 1u << 3;
inline constexpr std::uint32_t kRf0rFovr = 1u << 4;
inline constexpr std::uint32_t kRf0rRfom = 1u << 5;
inline constexpr std::uint32_t kIerFmpie0 = 1u << 1;
inline constexpr std::uint32_t kIerFovie0 = 1u << 3;
inline constexpr std::uint32_t kIerEwgie = 1u << 8;
inline constexpr std::uint32_t kIerEpvie = 1u << 9;
inline constexpr std::uint32_t kIerBofie = 1u << 10;
inline constexpr std::uint32_t kIerLecie = 1u << 11;
inline constexpr std::uint32_t kIerErrie = 1u << 15;
inline constexpr std::uint32_t kEsrEwgf = 1u << 0;
inline constexpr std::uint32_t kEsrEpvf = 1u << 1;
inline constexpr std::uint32_t kEsrBoff = 1u << 2;
inline constexpr std::uint32_t kEsrLecMask = 0x7u << 4;
inline constexpr std::uint32_t kMsrErri = 1u << 2;
inline constexpr std::uint32_t kTirTxrq = 1u << 0;
inline constexpr std::uint32_t kTirRtr = 1u << 1;
inline constexpr std::uint32_t kTirIde = 1u << 2;
inline constexpr std::uint32_t kFmrFinit = 1u << 0;
}  // namespace bit

// Error frame reported through can_receive: id carries these class bits (the SocketCAN
// CAN_ERR_* classes they correspond to), data[0] the last error code, data[1] TEC, data[2] REC.
inline constexpr std::uint32_t kErrorBusOff = 0x040;     // CAN_ERR_BUSOFF
inline constexpr std::uint32_t kErrorController = 0x004; // CAN_ERR_CRTL (warning / passive)
inline constexpr std::uint32_t kErrorProtocol = 0x008;   // CAN_ERR_PROT (last error code set)

// Each field has one writer (the RX0 handler, the SCE handler, or thread mode), so no update
// is lost when the handlers nest.
struct Counters {
  std::uint32_t rx_frames = 0;          // RX0 handler
  std::uint32_t rx_ring_drops = 0;      // RX0 handler: data ring full, the application did not keep up
  std::uint32_t rx_fifo_overruns = 0;   // RX0 handler: hardware FIFO overrun (interrupt latency)
  std::uint32_t tx_frames = 0;          // thread mode
  std::uint32_t tx_no_mailbox = 0;      // thread mode
  std::uint32_t error_events = 0;       // SCE handler
  std::uint32_t error_ring_drops = 0;   // SCE handler: error ring full
};

class Driver {
 public:
  explicit Driver(std::uintptr_t base) : base_(base) {}

  // Leaves sleep, enters initialisation, programs timing and filters, joins the bus. The clock
  // of the cell and its pins must already be set up. False when the cell does not acknowledge a
  // mode change within the poll budget (no clock, pins not configured, or bus stuck dominant).
  bool start(const BitTiming& timing, const FilterPlan& filters);

  // Interrupt handlers; the board's vector table calls them.
  void on_rx0_interrupt();
  void on_status_change_interrupt();

  bool receive(can::Frame& out);
  bool transmit(const can::Frame& frame);
  // Aborts pending transmissions and queues frame in mailbox 0: used by the fault handler to
  // put the safe command on the bus before the watchdog resets the core.
  void force_transmit(const can::Frame& frame);

  Counters counters() const {
    Counters c = counters_;
    c.rx_ring_drops = rx_.data_drops();
    c.error_ring_drops = rx_.error_drops();
    return c;
  }

 private:
  std::uintptr_t base_;
  RxQueues<> rx_;
  Counters counters_;
};

}  // namespace fopid::board::bxcan
