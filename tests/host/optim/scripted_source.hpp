#pragma once
// A scripted random source for the optimiser tests: uniform() replays the given draws in a cycle,
// so every operator and every derived draw (normal(), index()) can be checked by hand.
#include <cstddef>
#include <utility>
#include <vector>

#include "host/optim/random_source.hpp"

namespace fopid::optim::test {

class Scripted final : public RandomSource {
 public:
  explicit Scripted(std::vector<double> v) : v_(std::move(v)) {}
  double uniform() override { return v_[i_++ % v_.size()]; }

 private:
  std::vector<double> v_;
  std::size_t i_ = 0;
};

}  // namespace fopid::optim::test
