#pragma once
// Adapts an integer (Q31) controller, such as fopid::runtime::Controller<Q31>, to the float
// interface of ControlApp. Signal scaling as in common/runtime/table.hpp: the error enters as
// e / error_full_scale * 2^31, the command leaves as u_q31 * command_full_scale / 2^31.
// Conversion: round to nearest, saturating at [-1, 1 - 2^-31] of full scale. In float32 the
// conversion keeps 24 significant bits: at full scale 1 pu the error is quantised to about
// 6e-8 pu near full scale and finer below, under the 2^-22 pu (2.4e-7 pu) measurement LSB on the bus.
#include <cstdint>

namespace fopid::fw {

template <class Q31Controller>
class Q31Law {
 public:
  Q31Law(Q31Controller& c, float error_full_scale, float command_full_scale)
      : c_(&c), error_fs_(error_full_scale), command_fs_(command_full_scale) {}

  float step(float error) { return from_q31(c_->step(to_q31(error / error_fs_)), command_fs_); }
  void reset() { c_->reset(); }
  void start(float command, float error) { c_->start(to_q31(command / command_fs_), to_q31(error / error_fs_)); }

  static std::int32_t to_q31(float x) {
    if (!(x == x)) return 0;
    if (x >= 1.0f) return INT32_MAX;
    if (x <= -1.0f) return INT32_MIN;
    const float s = x * 2147483648.0f;
    return static_cast<std::int32_t>(s < 0.0f ? s - 0.5f : s + 0.5f);
  }
  static float from_q31(std::int32_t q, float full_scale) {
    return static_cast<float>(q) * (full_scale / 2147483648.0f);
  }

 private:
  Q31Controller* c_;
  float error_fs_;
  float command_fs_;
};

}  // namespace fopid::fw
