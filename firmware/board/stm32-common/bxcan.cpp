#include "firmware/board/stm32-common/bxcan.hpp"

#include "firmware/board/cortex-m/mmio.hpp"

namespace fopid::board::bxcan {

namespace {
// Mode changes take 11 recessive bits (22 us at 500 kbit/s); this bounds the wait at a few ms at
// 168 MHz without needing a timer before the clock tree is known good.
constexpr std::uint32_t kModePollBudget = 1000000;

bool wait_for(std::uintptr_t address, std::uint32_t mask, std::uint32_t expected) {
  for (std::uint32_t i = 0; i < kModePollBudget; ++i) {
    if ((reg32(address) & mask) == expected) return true;
  }
  return false;
}

std::uint32_t load_bytes(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}
void store_bytes(std::uint8_t* p, std::uint32_t v) {
  p[0] = static_cast<std::uint8_t>(v);
  p[1] = static_cast<std::uint8_t>(v >> 8);
  p[2] = static_cast<std::uint8_t>(v >> 16);
  p[3] = static_cast<std::uint8_t>(v >> 24);
}

void write_mailbox(std::uintptr_t mailbox, const can::Frame& frame) {
  const std::uint32_t tir = frame.extended ? ((frame.id & 0x1FFFFFFFu) << 3) | bit::kTirIde
                                           : (frame.id & 0x7FFu) << 21;
  reg32(mailbox + (reg::kTdt0r - reg::kTi0r)) = frame.dlc > 8 ? 8u : frame.dlc;
  reg32(mailbox + (reg::kTdl0r - reg::kTi0r)) = load_bytes(frame.data);
  reg32(mailbox + (reg::kTdh0r - reg::kTi0r)) = load_bytes(frame.data + 4);
  reg32(mailbox) = tir | bit::kTirTxrq;
}
}  // namespace

bool Driver::start(const BitTiming& timing, const FilterPlan& filters) {
  if (!timing.valid || !filters.valid) return false;
  clear_bits(base_ + reg::kMcr, bit::kMcrSleep);
  set_bits(base_ + reg::kMcr, bit::kMcrInrq);
  if (!wait_for(base_ + reg::kMsr, bit::kMsrInak | bit::kMsrSlak, bit::kMsrInak)) return false;
  reg32(base_ + reg::kMcr) = bit::kMcrInrq | bit::kMcrTxfp | bit::kMcrAbom;
  reg32(base_ + reg::kBtr) = timing.btr();

  // Filters: RM0090 32.7.4; FINIT blocks reception while the banks are rewritten.
  set_bits(base_ + reg::kFmr, bit::kFmrFinit);
  reg32(base_ + reg::kFa1r) = 0;
  reg32(base_ + reg::kFm1r) = filters.fm1r;
  reg32(base_ + reg::kFs1r) = filters.fs1r;
  reg32(base_ + reg::kFfa1r) = filters.ffa1r;
  for (std::size_t bank = 0; bank < filters.banks; ++bank) {
    reg32(base_ + reg::kF0r1 + 8 * bank) = filters.fr1[bank];
    reg32(base_ + reg::kF0r1 + 8 * bank + 4) = filters.fr2[bank];
  }
  reg32(base_ + reg::kFa1r) = filters.fa1r;
  clear_bits(base_ + reg::kFmr, bit::kFmrFinit);

  reg32(base_ + reg::kIer) = bit::kIerFmpie0 | bit::kIerFovie0 | bit::kIerErrie | bit::kIerEwgie |
                             bit::kIerEpvie | bit::kIerBofie | bit::kIerLecie;
  clear_bits(base_ + reg::kMcr, bit::kMcrInrq);
  return wait_for(base_ + reg::kMsr, bit::kMsrInak, 0);
}

void Driver::on_rx0_interrupt() {
  const std::uintptr_t rf0r = base_ + reg::kRf0r;
  if ((reg32(rf0r) & bit::kRf0rFovr) != 0) {
    ++counters_.rx_fifo_overruns;
    reg32(rf0r) = bit::kRf0rFovr;  // rc_w1
  }
  while ((reg32(rf0r) & bit::kRf0rFmpMask) != 0) {
    const std::uint32_t rir = reg32(base_ + reg::kRi0r);
    can::Frame f;
    f.extended = (rir & bit::kTirIde) != 0;
    f.id = f.extended ? rir >> 3 : rir >> 21;
    const std::uint32_t dlc = reg32(base_ + reg::kRdt0r) & 0xFu;
    f.dlc = static_cast<std::uint8_t>(dlc > 8 ? 8 : dlc);
    store_bytes(f.data, reg32(base_ + reg::kRdl0r));
    store_bytes(f.data + 4, reg32(base_ + reg::kRdh0r));
    reg32(rf0r) = bit::kRf0rRfom;  // release the output mailbox
    ++counters_.rx_frames;
    rx_.push_data(f);
  }
}

void Driver::on_status_change_interrupt() {
  const std::uint32_t esr = reg32(base_ + reg::kEsr);
  reg32(base_ + reg::kMsr) = bit::kMsrErri;  // rc_w1
  can::Frame f;
  f.error = true;
  f.dlc = 8;
  if ((esr & bit::kEsrBoff) != 0) f.id |= kErrorBusOff;
  if ((esr & (bit::kEsrEwgf | bit::kEsrEpvf)) != 0) f.id |= kErrorController;
  const std::uint32_t lec = (esr & bit::kEsrLecMask) >> 4;
  if (lec != 0 && lec != 7) f.id |= kErrorProtocol;
  f.data[0] = static_cast<std::uint8_t>(lec);
  f.data[1] = static_cast<std::uint8_t>(esr >> 16);  // TEC
  f.data[2] = static_cast<std::uint8_t>(esr >> 24);  // REC
  // LEC is sticky until software writes it; 7 means "no new error since last write".
  write_field(base_ + reg::kEsr, bit::kEsrLecMask, 7u << 4);
  ++counters_.error_events;
  rx_.push_error(f);
}

bool Driver::receive(can::Frame& out) { return rx_.receive(out); }

bool Driver::transmit(const can::Frame& frame) {
  const std::uint32_t tsr = reg32(base_ + reg::kTsr);
  for (std::uint32_t box = 0; box < 3; ++box) {
    if ((tsr & (bit::kTsrTme0 << box)) != 0) {
      write_mailbox(base_ + reg::kTi0r + 0x10u * box, frame);
      ++counters_.tx_frames;
      return true;
    }
  }
  ++counters_.tx_no_mailbox;
  return false;
}

void Driver::force_transmit(const can::Frame& frame) {
  // ABRQ0..2 (TSR bits 7, 15, 23): abort whatever is pending, then use mailbox 0.
  reg32(base_ + reg::kTsr) = (1u << 7) | (1u << 15) | (1u << 23);
  for (std::uint32_t i = 0; i < kModePollBudget && (reg32(base_ + reg::kTsr) & bit::kTsrTme0) == 0; ++i) {
  }
  write_mailbox(base_ + reg::kTi0r, frame);
}

}  // namespace fopid::board::bxcan
