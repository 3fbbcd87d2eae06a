#pragma once
// Seeded Gaussian measurement noise. The engine is std::mt19937_64 (its sequence is fixed by the
// C++ standard) and the normal deviates come from the Box-Muller transform written here, because
// std::normal_distribution differs between standard libraries: the same seed gives the same
// noise on every platform.
#include <cstdint>
#include <random>

namespace fopid::hosted {

class MeasurementNoise {
 public:
  MeasurementNoise(double std_pu, std::uint64_t seed) : std_pu_(std_pu), engine_(seed) {}

  double next_pu();

 private:
  double uniform_open01();
  double std_pu_;
  std::mt19937_64 engine_;
  bool have_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace fopid::hosted
