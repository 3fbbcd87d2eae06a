#pragma once
// Fault injection between the plant and the bus. Every fault is scheduled on the control-period
// index k (t = k Ts) so that lockstep runs are repeatable; random choices use their own seeded
// std::mt19937_64 streams.
//
// Classes (JSON "type", see scenario files):
//   loss          each measurement frame in [from_s, to_s) is dropped with probability `rate`
//   burst_loss    `frames` consecutive measurement frames from at_s are dropped
//   bad_crc       CRC byte of `frames` frames from at_s is inverted
//   stale_counter `frames` frames from at_s repeat the previous frame's counter (CRC valid)
//   jumped_counter one frame at at_s has its counter advanced by `jump` extra steps (CRC valid);
//                 the counter sequence continues from the jumped value
//   wrong_dlc     `frames` frames from at_s are sent with DLC `dlc` (payload kept, CRC of DBC length)
//   nan_value     `frames` frames from at_s carry the all-ones raw value (0xFFFFFF for the 24-bit
//                 voltage): a scaled integer cannot hold NaN, so a sensor reports "not a number"
//                 this way; it decodes to 4 - 2^-22 pu, outside the DBC range [0, 3] (CRC valid)
//   out_of_range  `frames` frames from at_s carry `value_pu` (raw, unsaturated; CRC valid; at
//                 most the all-ones raw value, 4 - 2^-22 pu; negative values wrap as raw bits)
//   delay         `frames` frames from at_s are held back and sent `delay_frames` periods late,
//                 just before that period's own frame (out of order, old counters)
//   flood         in [from_s, to_s), `per_period` frames (default 10: 10x the loop rate) with
//                 foreign standard IDs (0x700..0x7FF, random payload) before each measurement
//   error_frames  in [from_s, to_s), `per_period` error frames (CAN_ERR_PROT, bit error) per period
//   silent        in [from_s, to_s) the plant sends nothing at all (no measurement, no set-point);
//                 in lockstep the plant listens for `wall_s` (default 0.5) of wall time at from_s
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/can/frame.hpp"

namespace fopid::hil {

enum class FaultType {
  loss, burst_loss, bad_crc, stale_counter, jumped_counter, wrong_dlc, nan_value, out_of_range,
  delay, flood, error_frames, silent
};

const char* fault_type_name(FaultType t);

struct FaultSpec {
  FaultType type = FaultType::loss;
  std::int64_t from_k = 0;  // first affected period
  std::int64_t to_k = 0;    // one past the last affected period (window faults)
  std::int64_t frames = 1;
  double rate = 0.0;
  std::int64_t jump = 5;
  std::uint8_t dlc = 2;
  double value_pu = 3.5;
  std::int64_t delay_frames = 2;
  std::int64_t per_period = 10;
  std::uint64_t seed = 1;
  double wall_s = 0.5;
};

// Parses one entry of a scenario's "faults" list; times are converted with ts_s.
bool parse_fault(const nlohmann::json& j, double ts_s, FaultSpec& out, std::string& error, const std::string& where);

struct InjectionCounts {
  std::uint64_t dropped = 0;
  std::uint64_t corrupted_crc = 0;
  std::uint64_t stale = 0;
  std::uint64_t jumped = 0;
  std::uint64_t wrong_dlc = 0;
  std::uint64_t bad_value = 0;
  std::uint64_t delayed = 0;
  std::uint64_t flood = 0;
  std::uint64_t error_frames = 0;
  std::uint64_t silent_periods = 0;
};

class FaultInjector {
 public:
  explicit FaultInjector(std::vector<FaultSpec> faults);

  // True when the plant must not transmit anything in period k.
  bool silent(std::int64_t k) const;
  // Wall time the lockstep plant listens at period k (start of a silent window), else 0.
  std::int64_t silent_wall_wait_us(std::int64_t k) const;

  // Frames to put on the bus in period k before the measurement (flood, error frames, delayed
  // measurements that are due now).
  void pre_measurement(std::int64_t k, std::vector<can::Frame>& out);

  // Transforms the clean measurement of period k (terminal voltage `v_pu`, E2E counter chosen
  // by the injector) into what is sent; appends zero or one frame. Returns true when a fault
  // touched this period's measurement.
  bool measurement(std::int64_t k, float v_pu, std::vector<can::Frame>& out);

  const InjectionCounts& counts() const { return counts_; }
  const std::vector<FaultSpec>& faults() const { return faults_; }

 private:
  bool active_window(const FaultSpec& f, std::int64_t k) const { return k >= f.from_k && k < f.to_k; }
  bool active_burst(const FaultSpec& f, std::int64_t k) const { return k >= f.from_k && k < f.from_k + f.frames; }
  // The frame goes out with this counter (repeated or jumped); the sequence continues after it.
  void send_with_counter(can::Frame& f, std::uint8_t counter);

  std::vector<FaultSpec> faults_;
  std::vector<std::mt19937_64> rngs_;
  std::vector<std::pair<std::int64_t, can::Frame>> delayed_;
  std::uint8_t counter_ = 0;
  std::uint8_t last_counter_ = 0;
  bool have_last_ = false;
  InjectionCounts counts_;
};

}  // namespace fopid::hil
