#include "hil/faults/fault_injector.hpp"

#include <algorithm>
#include <cmath>

#include "common/can/avr_codec.hpp"
#include "common/can/avr_messages.hpp"
#include "common/can/e2e.hpp"

namespace fopid::hil {

namespace {

struct TypeName {
  FaultType type;
  const char* name;
  bool window;  // scheduled over [from_s, to_s) rather than from at_s for `frames` periods
};

constexpr TypeName kTypes[] = {
    {FaultType::loss, "loss", true},
    {FaultType::burst_loss, "burst_loss", false},
    {FaultType::bad_crc, "bad_crc", false},
    {FaultType::stale_counter, "stale_counter", false},
    {FaultType::jumped_counter, "jumped_counter", false},
    {FaultType::wrong_dlc, "wrong_dlc", false},
    {FaultType::nan_value, "nan_value", false},
    {FaultType::out_of_range, "out_of_range", false},
    {FaultType::delay, "delay", false},
    {FaultType::flood, "flood", true},
    {FaultType::error_frames, "error_frames", true},
    {FaultType::silent, "silent", true},
};

std::int64_t to_period(double t_s, double ts_s) { return static_cast<std::int64_t>(std::llround(t_s / ts_s)); }

bool get_number(const nlohmann::json& j, const char* key, double lo, double hi, double& out, std::string& error,
                const std::string& where, bool required) {
  if (!j.contains(key)) {
    if (required) error = where + "." + key + " is required";
    return !required;
  }
  if (!j[key].is_number() || !std::isfinite(j[key].get<double>())) {
    error = where + "." + key + " must be a finite number";
    return false;
  }
  out = j[key].get<double>();
  if (out < lo || out > hi) {
    error = where + "." + key + " must lie in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    return false;
  }
  return true;
}

std::uint32_t all_ones_raw() {
  return static_cast<std::uint32_t>((std::uint64_t{1} << can::avr::kMeasTerminalVoltage.length) - 1u);
}

// Largest value_pu that the raw signal holds without wrapping.
double max_raw_pu() {
  return static_cast<double>(all_ones_raw()) * static_cast<double>(can::avr::kMeasTerminalVoltage.factor);
}

// A bad value sent as a well-formed frame: the raw voltage replaced, the E2E header recomputed
// for the frame's own counter, so that only the receiver's range check can catch it.
void set_measurement_raw(can::Frame& f, std::uint32_t raw) {
  can::raw_set(f, can::avr::kMeasTerminalVoltage, raw);
  const auto counter = static_cast<std::uint8_t>(can::raw_get(f, can::avr::kMeasurementSignals[can::avr::kCounterSignal]));
  can::e2e_protect(f, can::avr::kMeasurement, counter);
}

}  // namespace

const char* fault_type_name(FaultType t) {
  for (const auto& e : kTypes) {
    if (e.type == t) return e.name;
  }
  return "?";
}

bool parse_fault(const nlohmann::json& j, double ts_s, FaultSpec& out, std::string& error, const std::string& where) {
  if (!j.is_object() || !j.contains("type") || !j["type"].is_string()) {
    error = where + " must be an object with a \"type\" string";
    return false;
  }
  const std::string type = j["type"].get<std::string>();
  const TypeName* tn = nullptr;
  for (const auto& e : kTypes) {
    if (type == e.name) tn = &e;
  }
  if (tn == nullptr) {
    error = where + ".type '" + type + "' is not a fault class";
    return false;
  }
  static const char* const kKnown[] = {"type", "from_s", "to_s", "at_s", "frames", "rate", "jump", "dlc",
                                       "value_pu", "delay_frames", "per_period", "seed", "wall_s"};
  for (const auto& item : j.items()) {
    const std::string& key = item.key();
    if (std::find_if(std::begin(kKnown), std::end(kKnown), [&](const char* k) { return key == k; }) == std::end(kKnown)) {
      error = where + "." + key + " is not a known fault field";
      return false;
    }
  }
  FaultSpec f;
  f.type = tn->type;
  double v = 0.0;
  if (tn->window) {
    double from = 0.0, to = 0.0;
    if (!get_number(j, "from_s", 0.0, 1e6, from, error, where, true)) return false;
    if (!get_number(j, "to_s", from, 1e6, to, error, where, true)) return false;
    f.from_k = to_period(from, ts_s);
    f.to_k = to_period(to, ts_s);
  } else {
    double at = 0.0;
    if (!get_number(j, "at_s", 0.0, 1e6, at, error, where, true)) return false;
    f.from_k = to_period(at, ts_s);
    v = 1.0;
    if (!get_number(j, "frames", 1.0, 1e6, v, error, where, false)) return false;
    f.frames = static_cast<std::int64_t>(v);
    f.to_k = f.from_k + f.frames;
  }
  if (f.type == FaultType::loss) {
    if (!get_number(j, "rate", 0.0, 1.0, f.rate, error, where, true)) return false;
  }
  if (f.type == FaultType::jumped_counter) {
    v = 5.0;
    if (!get_number(j, "jump", 1.0, 14.0, v, error, where, false)) return false;
    f.jump = static_cast<std::int64_t>(v);
  }
  if (f.type == FaultType::wrong_dlc) {
    v = 2.0;
    if (!get_number(j, "dlc", 0.0, 8.0, v, error, where, false)) return false;
    f.dlc = static_cast<std::uint8_t>(v);
    if (f.dlc == can::avr::kMeasurement.dlc) {
      error = where + ".dlc must differ from the DBC length " + std::to_string(can::avr::kMeasurement.dlc);
      return false;
    }
  }
  if (f.type == FaultType::out_of_range) {
    if (!get_number(j, "value_pu", -100.0, max_raw_pu(), f.value_pu, error, where, false)) return false;
  }
  if (f.type == FaultType::delay) {
    v = 2.0;
    if (!get_number(j, "delay_frames", 1.0, 1000.0, v, error, where, false)) return false;
    f.delay_frames = static_cast<std::int64_t>(v);
  }
  if (f.type == FaultType::flood || f.type == FaultType::error_frames) {
    v = 10.0;
    if (!get_number(j, "per_period", 1.0, 100.0, v, error, where, false)) return false;
    f.per_period = static_cast<std::int64_t>(v);
  }
  if (f.type == FaultType::silent) {
    if (!get_number(j, "wall_s", 0.0, 60.0, f.wall_s, error, where, false)) return false;
  }
  if (j.contains("seed")) {
    if (!j["seed"].is_number_unsigned()) {
      error = where + ".seed must be a non-negative integer";
      return false;
    }
    f.seed = j["seed"].get<std::uint64_t>();
  }
  out = f;
  return true;
}

FaultInjector::FaultInjector(std::vector<FaultSpec> faults) : faults_(std::move(faults)) {
  rngs_.reserve(faults_.size());
  for (const auto& f : faults_) rngs_.emplace_back(f.seed);
}

bool FaultInjector::silent(std::int64_t k) const {
  return std::any_of(faults_.begin(), faults_.end(),
                     [&](const FaultSpec& f) { return f.type == FaultType::silent && active_window(f, k); });
}

std::int64_t FaultInjector::silent_wall_wait_us(std::int64_t k) const {
  for (const auto& f : faults_) {
    if (f.type == FaultType::silent && k == f.from_k && f.to_k > f.from_k) {
      return static_cast<std::int64_t>(f.wall_s * 1e6);
    }
  }
  return 0;
}

void FaultInjector::pre_measurement(std::int64_t k, std::vector<can::Frame>& out) {
  if (silent(k)) {
    ++counts_.silent_periods;
    return;
  }
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const FaultSpec& f = faults_[i];
    if (f.type == FaultType::flood && active_window(f, k)) {
      for (std::int64_t n = 0; n < f.per_period; ++n) {
        can::Frame fr;
        const std::uint64_t r = rngs_[i]();
        fr.id = 0x700u + static_cast<std::uint32_t>(r & 0xFFu);
        fr.dlc = 8;
        for (int b = 0; b < 8; ++b) fr.data[b] = static_cast<std::uint8_t>(r >> (8 * b));
        out.push_back(fr);
        ++counts_.flood;
      }
    }
    if (f.type == FaultType::error_frames && active_window(f, k)) {
      for (std::int64_t n = 0; n < f.per_period; ++n) {
        can::Frame fr;
        fr.error = true;
        fr.id = 0x08u;  // CAN_ERR_PROT: protocol violation
        fr.dlc = 8;
        fr.data[2] = 0x04;  // CAN_ERR_PROT_BIT1: unable to send recessive bit
        out.push_back(fr);
        ++counts_.error_frames;
      }
    }
  }
  // Delayed measurements due now go out before this period's own frame.
  auto due = std::stable_partition(delayed_.begin(), delayed_.end(), [&](const auto& d) { return d.first != k; });
  for (auto it = due; it != delayed_.end(); ++it) out.push_back(it->second);
  delayed_.erase(due, delayed_.end());
}

void FaultInjector::send_with_counter(can::Frame& f, std::uint8_t counter) {
  can::e2e_protect(f, can::avr::kMeasurement, counter);
  counter_ = static_cast<std::uint8_t>((counter + 1) % can::kE2eCounterModulo);
}

bool FaultInjector::measurement(std::int64_t k, float v_pu, std::vector<can::Frame>& out) {
  if (silent(k)) return true;
  const std::uint8_t counter = counter_;
  can::Frame f = can::avr::encode(can::avr::Measurement{v_pu}, counter);
  counter_ = static_cast<std::uint8_t>((counter_ + 1) % can::kE2eCounterModulo);
  bool touched = false;
  bool drop = false;
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const FaultSpec& fs = faults_[i];
    switch (fs.type) {
      case FaultType::loss:
        if (active_window(fs, k)) {
          const double u = static_cast<double>(rngs_[i]() >> 11) * 0x1.0p-53;
          if (u < fs.rate) drop = true;
        }
        break;
      case FaultType::burst_loss:
        if (active_burst(fs, k)) drop = true;
        break;
      case FaultType::stale_counter:
        if (active_burst(fs, k) && have_last_) {
          send_with_counter(f, last_counter_);
          ++counts_.stale;
          touched = true;
        }
        break;
      case FaultType::jumped_counter:
        if (k == fs.from_k) {
          const auto jumped = static_cast<std::uint8_t>((counter + fs.jump) % can::kE2eCounterModulo);
          send_with_counter(f, jumped);
          ++counts_.jumped;
          touched = true;
        }
        break;
      case FaultType::nan_value:
        if (active_burst(fs, k)) {
          set_measurement_raw(f, all_ones_raw());
          ++counts_.bad_value;
          touched = true;
        }
        break;
      case FaultType::out_of_range:
        if (active_burst(fs, k)) {
          const auto& sig = can::avr::kMeasTerminalVoltage;
          const double raw = std::round(fs.value_pu / static_cast<double>(sig.factor));
          set_measurement_raw(f, static_cast<std::uint32_t>(static_cast<std::int64_t>(raw)) & all_ones_raw());
          ++counts_.bad_value;
          touched = true;
        }
        break;
      default:
        break;
    }
  }
  // Corruptions that must act on the final payload come last.
  for (const FaultSpec& fs : faults_) {
    if (fs.type == FaultType::bad_crc && active_burst(fs, k)) {
      f.data[0] = static_cast<std::uint8_t>(~f.data[0]);
      ++counts_.corrupted_crc;
      touched = true;
    }
    if (fs.type == FaultType::wrong_dlc && active_burst(fs, k)) {
      f.dlc = fs.dlc;
      ++counts_.wrong_dlc;
      touched = true;
    }
  }
  last_counter_ = static_cast<std::uint8_t>(can::raw_get(f, can::avr::kMeasurementSignals[can::avr::kCounterSignal]));
  have_last_ = true;
  if (drop) {
    ++counts_.dropped;
    return true;
  }
  for (const FaultSpec& fs : faults_) {
    if (fs.type == FaultType::delay && active_burst(fs, k)) {
      delayed_.emplace_back(k + fs.delay_frames, f);
      ++counts_.delayed;
      return true;
    }
  }
  out.push_back(f);
  return touched;
}

}  // namespace fopid::hil
