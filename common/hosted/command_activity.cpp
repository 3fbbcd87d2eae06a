#include "common/hosted/command_activity.hpp"

#include <cmath>
#include <limits>

namespace fopid::hosted {

CommandActivity command_activity(const std::vector<double>& u, double ts_s, double lo, double hi, double tail_fraction) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  if (u.empty()) return {kNaN, kNaN};
  std::size_t tail = static_cast<std::size_t>(std::ceil(tail_fraction * static_cast<double>(u.size())));
  if (tail == 0) tail = 1;
  if (tail > u.size()) tail = u.size();
  const std::size_t from = u.size() - tail;
  double mean = 0.0;
  for (std::size_t k = from; k < u.size(); ++k) mean += u[k];
  mean /= static_cast<double>(tail);
  double sq = 0.0;
  for (std::size_t k = from; k < u.size(); ++k) sq += (u[k] - mean) * (u[k] - mean);
  std::size_t at_limits = 0;
  for (const double v : u) at_limits += (v <= lo || v >= hi) ? 1 : 0;
  return {std::sqrt(sq / static_cast<double>(tail)), ts_s * static_cast<double>(at_limits)};
}

}  // namespace fopid::hosted
