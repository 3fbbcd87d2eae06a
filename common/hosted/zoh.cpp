#include "common/hosted/zoh.hpp"

#include <unsupported/Eigen/MatrixFunctions>

namespace fopid::hosted {

ZohModel zoh_discretise(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double h_s) {
  const Eigen::Index n = a.rows();
  const Eigen::Index m = b.cols();
  Eigen::MatrixXd aug = Eigen::MatrixXd::Zero(n + m, n + m);
  aug.topLeftCorner(n, n) = a * h_s;
  aug.topRightCorner(n, m) = b * h_s;
  const Eigen::MatrixXd e = aug.exp();
  return ZohModel{e.topLeftCorner(n, n), e.topRightCorner(n, m)};
}

}  // namespace fopid::hosted
