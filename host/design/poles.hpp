#pragma once
// Eigenvalues of a real matrix after diagonal balancing. The loop models mix corner frequencies
// from 1e-3 to 1e4 rad/s; balancing (Parlett-Reinsch, powers of two so it is exact) keeps the
// eigenvalue error near machine precision relative to the balanced norm.
#include <Eigen/Dense>
#include <complex>
#include <vector>

namespace fopid::design {

struct PoleSummary {
  std::vector<std::complex<double>> poles;
  std::complex<double> slowest;  // the pole with the largest real part
  int rhp_count = 0;             // poles with real part >= 0 or NaN (a matrix that overflowed)
  bool stable = false;           // solver converged, every entry finite, every pole in the open LHP
};

// Scales a in place by D^-1 a D with D a diagonal of powers of two.
void balance_in_place(Eigen::MatrixXd& a);

PoleSummary poles_of(Eigen::MatrixXd a);

}  // namespace fopid::design
