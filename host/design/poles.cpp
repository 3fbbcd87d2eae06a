#include "host/design/poles.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

namespace fopid::design {

void balance_in_place(Eigen::MatrixXd& a) {
  const Eigen::Index n = a.rows();
  bool converged = false;
  for (int sweep = 0; sweep < 100 && !converged; ++sweep) {
    converged = true;
    for (Eigen::Index i = 0; i < n; ++i) {
      double col = 0.0, row = 0.0;
      for (Eigen::Index j = 0; j < n; ++j) {
        if (j == i) continue;
        col += std::fabs(a(j, i));
        row += std::fabs(a(i, j));
      }
      // An infinite or NaN norm has no power of two that balances it (inf >= 2 inf stays true).
      if (col == 0.0 || row == 0.0 || !std::isfinite(col) || !std::isfinite(row)) continue;
      const double total = col + row;
      double f = 1.0;
      // find the power of two f that makes column and row norms closest: col f ~ row / f
      while (col < row / 2.0) {
        f *= 2.0;
        col *= 4.0;
      }
      while (col >= row * 2.0) {
        f /= 2.0;
        col /= 4.0;
      }
      if ((col + row) / f < 0.95 * total && f != 1.0) {
        converged = false;
        a.col(i) *= f;
        a.row(i) /= f;
      }
    }
  }
}

PoleSummary poles_of(Eigen::MatrixXd a) {
  PoleSummary s;
  if (a.rows() == 0) {
    s.stable = true;
    s.slowest = {-std::numeric_limits<double>::infinity(), 0.0};
    return s;
  }
  if (!a.allFinite()) {
    // A loop whose model overflowed (gains near 1e308) has no eigenvalues to trust: unstable.
    s.poles.assign(static_cast<std::size_t>(a.rows()), {std::numeric_limits<double>::quiet_NaN(), 0.0});
    s.slowest = s.poles.front();
    s.rhp_count = static_cast<int>(a.rows());
    s.stable = false;
    return s;
  }
  balance_in_place(a);
  Eigen::EigenSolver<Eigen::MatrixXd> es(a, false);
  const auto& ev = es.eigenvalues();
  s.poles.assign(ev.data(), ev.data() + ev.size());
  s.slowest = s.poles.front();
  for (const auto& p : s.poles) {
    if (p.real() > s.slowest.real() || std::isnan(p.real())) s.slowest = p;
    if (!(p.real() < 0.0)) ++s.rhp_count;  // NaN counts as unstable
  }
  s.stable = es.info() == Eigen::Success && s.rhp_count == 0;
  return s;
}

}  // namespace fopid::design
