#pragma once
// Exact zero-order-hold discretisation of x' = A x + B u over a step h:
//   x[k+1] = Phi x[k] + Gamma u[k],  Phi = e^(A h),  Gamma = integral_0^h e^(A s) ds B.
// Both come from one matrix exponential of the augmented matrix [[A, B], [0, 0]] h (Van Loan),
// computed by Eigen's MatrixFunctions (scaling and squaring with Pade approximants, accurate to a
// few ulps of the norm). "Exact" means: for inputs that are constant over each step the sampled
// states equal the continuous solution up to that rounding, with no truncation error. The plant
// simulator, the tuner's deployed-loop simulation and sampled-loop analysis, and the design
// core's step response all discretise through this one function.
#include <Eigen/Dense>

namespace fopid::hosted {

struct ZohModel {
  Eigen::MatrixXd phi;
  Eigen::MatrixXd gamma;
};

ZohModel zoh_discretise(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double h_s);

}  // namespace fopid::hosted
