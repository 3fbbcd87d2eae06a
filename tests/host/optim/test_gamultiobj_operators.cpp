#include "host/optim/gamultiobj_operators.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "host/optim/prng_source.hpp"

using fopid::optim::GamultiobjParams;
using fopid::optim::Population;

namespace {

Population random_parents(fopid::optim::RandomSource& rng, std::size_t n, std::size_t dim) {
  Population p(n, dim, 2);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < dim; ++j) p.x(i)[j] = rng.uniform();
    p.rank(i) = i % 3;
    p.crowding(i) = rng.uniform();
  }
  return p;
}

// Child of intermediate crossover lies in the box spanned by the parents, so within the parents'
// bounding box; a mutation child differs from some parent in at most one gene.
bool differs_in_at_most_one_gene(const Population& parents, std::span<const double> child) {
  for (std::size_t i = 0; i < parents.size(); ++i) {
    std::size_t diff = 0;
    for (std::size_t j = 0; j < child.size(); ++j) diff += parents.x(i)[j] != child[j];
    if (diff <= 1) return true;
  }
  return false;
}

// Children of random parents in [0, 1]^dim from the gamultiobj operators at `generation` of
// `generations`, with the given crossover fraction.
struct Brood {
  Population parents;
  Population kids;
};
Brood breed(std::uint64_t seed, std::size_t n_parents, std::size_t dim, double crossover_fraction, std::size_t n_kids,
            std::size_t generation, std::size_t generations) {
  fopid::optim::PrngSource rng(seed);
  Brood b{random_parents(rng, n_parents, dim), Population(n_kids, dim, 2)};
  const std::vector<double> lo(dim, 0.0), hi(dim, 1.0);
  GamultiobjParams params;
  params.crossover_fraction = crossover_fraction;
  fopid::optim::gamultiobj_offspring(b.parents, lo, hi, params, generation, generations, rng, b.kids);
  return b;
}

}  // namespace

TEST(Gamultiobj, CrossoverAndMutationCountsAndShapes) {
  const std::size_t dim = 5;
  const auto [parents, kids] = breed(9, 40, dim, 0.6, 30, 1, 10);
  // round(0.6 * 30) = 18 crossover children, then 12 mutation children.
  for (std::size_t c = 0; c < 30; ++c) {
    for (std::size_t j = 0; j < dim; ++j) {
      ASSERT_GE(kids.x(c)[j], 0.0);
      ASSERT_LE(kids.x(c)[j], 1.0);
    }
    if (c >= 18) {
      EXPECT_TRUE(differs_in_at_most_one_gene(parents, kids.x(c))) << c;
    }
  }
  std::size_t mixed = 0;
  for (std::size_t c = 0; c < 18; ++c) mixed += !differs_in_at_most_one_gene(parents, kids.x(c));
  EXPECT_GT(mixed, 15u);
}

TEST(Gamultiobj, MutationScaleShrinksToZeroAtTheLastGeneration) {
  const std::size_t dim = 3;
  const auto [parents, kids] = breed(4, 20, dim, 0.0, 20, 10, 10);
  for (std::size_t c = 0; c < 20; ++c) {
    bool equals_a_parent = false;
    for (std::size_t i = 0; i < parents.size(); ++i) {
      bool same = true;
      for (std::size_t j = 0; j < dim; ++j) same = same && parents.x(i)[j] == kids.x(c)[j];
      equals_a_parent = equals_a_parent || same;
    }
    EXPECT_TRUE(equals_a_parent);
  }
}
