#include "common/hosted/step_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace fopid::hosted {

namespace {

// Time at which the segment from sample i-1 to sample i reaches `level`.
double crossing(const std::vector<double>& t, const std::vector<double>& y, std::size_t i, double level) {
  const double dy = y[i] - y[i - 1];
  if (dy == 0.0) return t[i];
  return t[i - 1] + (t[i] - t[i - 1]) * (level - y[i - 1]) / dy;
}

}  // namespace

StepMetrics step_metrics(const std::vector<double>& t_s, const std::vector<double>& reference,
                         const std::vector<double>& y, const StepWindow& w) {
  StepMetrics m;
  m.step_time_s = w.step_time_s;
  std::size_t first = 0;
  while (first < t_s.size() && t_s[first] < w.step_time_s) ++first;
  std::size_t last = first;
  while (last < t_s.size() && t_s[last] <= w.end_s) ++last;
  if (first >= last) return m;
  m.y0 = !std::isnan(w.y0) ? w.y0 : first > 0 ? y[first - 1] : y[first];
  m.target = !std::isnan(w.target) ? w.target : reference[first];
  m.horizon_s = t_s[last - 1] - w.step_time_s;
  const double span = m.target - m.y0;
  const double dir = span >= 0.0 ? 1.0 : -1.0;
  const double band = 0.02 * std::abs(span);
  const double level10 = m.y0 + 0.1 * span, level90 = m.y0 + 0.9 * span;

  std::size_t peak = first;
  double t10 = StepWindow::kUnset, t90 = StepWindow::kUnset;
  double settled_since = std::abs(y[first] - m.target) > band ? StepWindow::kUnset : w.step_time_s;
  bool ever_outside = std::isnan(settled_since);
  auto reached = [&](double v, double level) { return dir * (v - level) >= 0.0; };
  if (reached(y[first], level10)) t10 = t_s[first];
  if (reached(y[first], level90)) t90 = t_s[first];
  for (std::size_t i = first + 1; i < last; ++i) {
    const double e0 = reference[i - 1] - y[i - 1], e1 = reference[i] - y[i];
    const double h = t_s[i] - t_s[i - 1];
    const double s0 = t_s[i - 1] - w.step_time_s, s1 = t_s[i] - w.step_time_s;
    m.iae += 0.5 * h * (std::abs(e0) + std::abs(e1));
    m.itse += 0.5 * h * (s0 * e0 * e0 + s1 * e1 * e1);
    if (dir * (y[i] - y[peak]) > 0.0) peak = i;
    if (std::isnan(t10) && reached(y[i], level10)) t10 = crossing(t_s, y, i, level10);
    if (std::isnan(t90) && reached(y[i], level90)) t90 = crossing(t_s, y, i, level90);
    const bool outside = std::abs(y[i] - m.target) > band;
    if (outside) {
      ever_outside = true;
      settled_since = StepWindow::kUnset;
    } else if (std::isnan(settled_since)) {
      settled_since = crossing(t_s, y, i, y[i - 1] > m.target ? m.target + band : m.target - band);
    }
  }
  m.peak_value = y[peak];
  m.peak_time_s = t_s[peak] - w.step_time_s;
  m.overshoot_pct = span != 0.0 ? std::max(0.0, 100.0 * dir * (m.peak_value - m.target) / std::abs(span)) : 0.0;
  m.rise_time_s = t90 - t10;  // NaN when either is
  m.settling_time_s = !ever_outside ? 0.0 : settled_since - w.step_time_s;
  if (!std::isnan(w.final_value)) {
    m.final_value = w.final_value;
  } else {
    const std::size_t tail = std::max<std::size_t>(1, (last - first) / 10);
    double sum = 0.0;
    for (std::size_t i = last - tail; i < last; ++i) sum += y[i];
    m.final_value = sum / static_cast<double>(tail);
  }
  m.steady_state_error = reference[last - 1] - m.final_value;
  return m;
}

}  // namespace fopid::hosted
