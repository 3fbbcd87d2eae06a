#pragma once
// A problem whose box and objective count are fixed when it is made: only evaluate() is left to
// write. The bounds are taken as given (run_nsga2 checks them).
#include <cstddef>
#include <utility>
#include <vector>

#include "host/optim/problem.hpp"

namespace fopid::optim {

class BoxProblem : public Problem {
 public:
  BoxProblem(std::vector<double> lower, std::vector<double> upper, std::size_t objectives)
      : lower_(std::move(lower)), upper_(std::move(upper)), objectives_(objectives) {}

  std::size_t dimension() const override { return lower_.size(); }
  std::size_t objective_count() const override { return objectives_; }
  const std::vector<double>& lower_bounds() const override { return lower_; }
  const std::vector<double>& upper_bounds() const override { return upper_; }

 private:
  std::vector<double> lower_, upper_;
  std::size_t objectives_;
};

}  // namespace fopid::optim
