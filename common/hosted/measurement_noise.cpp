#include "common/hosted/measurement_noise.hpp"

#include <cmath>
#include <numbers>

namespace fopid::hosted {

double MeasurementNoise::uniform_open01() {
  // 53 random bits mapped to (0, 1): never 0, so log() below is finite.
  const std::uint64_t bits = engine_() >> 11;
  return (static_cast<double>(bits) + 0.5) * 0x1.0p-53;
}

double MeasurementNoise::next_pu() {
  if (std_pu_ == 0.0) return 0.0;
  if (have_spare_) {
    have_spare_ = false;
    return std_pu_ * spare_;
  }
  const double u1 = uniform_open01();
  const double u2 = uniform_open01();
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double angle = 2.0 * std::numbers::pi * u2;
  spare_ = r * std::sin(angle);
  have_spare_ = true;
  return std_pu_ * r * std::cos(angle);
}

}  // namespace fopid::hosted
