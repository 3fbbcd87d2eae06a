// Fuzz target: the CAN frame decoder (E2E receiver, typed decoders, generic signal access).
// Input: [flags][id selector][dlc][8 data bytes][counter]... repeated. Flag bit 0 asks the target
// to apply a valid E2E header first, so that inputs get past the CRC and reach the range checks.
// Invariants: nothing crashes or reads out of bounds; an accepted frame decodes to values inside
// the DBC range; re-encoding a decoded frame and decoding again gives the same values.
#include <cstddef>
#include <cstdint>

#include "common/can/avr_codec.hpp"
#include "common/can/avr_messages.hpp"
#include "common/can/codec.hpp"
#include "common/can/e2e.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace {

using namespace fopid::can;
using namespace fopid::can::avr;

template <class T>
void roundtrip(const Frame& f, std::uint8_t counter) {
  T v{};
  if (decode(f, v) != DecodeStatus::ok) return;
  T w{};
  FOPID_FUZZ_CHECK(decode(encode(v, counter), w) == DecodeStatus::ok);
  const Frame a = encode(v, counter);
  const Frame b = encode(w, counter);
  for (int i = 0; i < 8; ++i) FOPID_FUZZ_CHECK(a.data[i] == b.data[i]);
}

void one_frame(const std::uint8_t* p, std::size_t n, E2eReceiver* rx) {
  const std::uint8_t flags = p[0];
  Frame f{};
  const MessageSpec& spec = *kAllMessages[p[1] % kMessageCount];
  f.id = (flags & 0x02u) ? static_cast<std::uint32_t>(p[1]) << 3 : spec.id;
  f.extended = (flags & 0x04u) != 0;
  f.error = (flags & 0x08u) != 0;
  f.dlc = (flags & 0x10u) ? static_cast<std::uint8_t>(p[2] % 16u) : spec.dlc;
  if (f.dlc > 8) f.dlc = 8;  // the board drivers clamp; Frame promises 0..8
  for (std::size_t i = 0; i < 8 && 3 + i < n; ++i) f.data[i] = p[3 + i];
  const std::uint8_t counter = n > 11 ? p[11] : 0;
  if (flags & 0x01u) e2e_protect(f, spec, counter);

  for (std::uint8_t m = 0; m < kMessageCount; ++m) {
    const auto r = rx[m].check(f, *kAllMessages[m]);
    if (r.status == E2eStatus::ok) FOPID_FUZZ_CHECK(r.lost < 15);
    for (std::uint8_t s = 0; s < kAllMessages[m]->signal_count; ++s) {
      const SignalSpec& sig = kAllMessages[m]->signals[s];
      const float v = physical_get(f, sig);
      FOPID_FUZZ_CHECK(is_finite(v));
    }
  }
  Measurement meas{};
  if (decode(f, meas) == DecodeStatus::ok) {
    FOPID_FUZZ_CHECK(in_range(kMeasurementSignals[2], meas.terminal_voltage_pu));
  }
  SetPoint sp{};
  if (decode(f, sp) == DecodeStatus::ok) FOPID_FUZZ_CHECK(in_range(kSetPointSignals[3], sp.voltage_ref_pu));
  DesignSelect ds{};
  if (decode(f, ds) == DecodeStatus::ok) FOPID_FUZZ_CHECK(ds.design_index <= 15);
  roundtrip<Measurement>(f, counter);
  roundtrip<FieldCommand>(f, counter);
  roundtrip<SetPoint>(f, counter);
  roundtrip<DesignSelect>(f, counter);
  roundtrip<Status>(f, counter);
  roundtrip<Status2>(f, counter);
  roundtrip<FaultReport>(f, counter);
  roundtrip<FaultReport2>(f, counter);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  E2eReceiver rx[kMessageCount] = {E2eReceiver(1), E2eReceiver(2), E2eReceiver(3),
                                   E2eReceiver(4), E2eReceiver(15), E2eReceiver(0),
                                   E2eReceiver(1), E2eReceiver(1)};
  constexpr std::size_t kRecord = 12;
  for (std::size_t off = 0; off + 3 <= size; off += kRecord) {
    one_frame(data + off, size - off < kRecord ? size - off : kRecord, rx);
  }
  return 0;
}
