// The external archive against brute force: the non-dominated subset of everything offered,
// computed by pairwise comparison, and the thinning rule checked on a front of known shape.
#include "host/optim/archive.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <vector>

using namespace fopid::optim;

namespace {

using Point = std::vector<double>;

bool dominates(const Point& a, const Point& b) {
  bool strictly = false;
  for (std::size_t m = 0; m < a.size(); ++m) {
    if (a[m] > b[m]) return false;
    strictly = strictly || a[m] < b[m];
  }
  return strictly;
}

Population batch_of(const std::vector<Point>& f, const std::vector<double>& violation) {
  Population p(f.size(), 1, f.front().size());
  for (std::size_t i = 0; i < f.size(); ++i) {
    p.x(i)[0] = static_cast<double>(i);
    std::copy(f[i].begin(), f[i].end(), p.f(i).begin());
    p.violation(i) = violation[i];
  }
  return p;
}

std::set<Point> members_of(const ParetoArchive& a) {
  std::set<Point> s;
  for (std::size_t i = 0; i < a.members().size(); ++i) {
    const auto f = a.members().f(i);
    s.insert(Point(f.begin(), f.end()));
  }
  return s;
}

}  // namespace

TEST(ParetoArchive, HoldsExactlyTheNonDominatedFeasibleOffersIn2dAnd3d) {
  for (const std::size_t m : {2u, 3u}) {
    std::mt19937_64 gen(m);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    // Large enough never to thin: the archive must then equal the brute-force set.
    ParetoArchive archive(100000, 1, m);
    std::vector<Point> feasible;
    for (int b = 0; b < 20; ++b) {
      std::vector<Point> f(50, Point(m));
      std::vector<double> v(50);
      for (std::size_t i = 0; i < f.size(); ++i) {
        // Near the simplex sum = 1, so that many points are mutually non-dominated; rounded to a
        // coarse grid so that ties and duplicates occur.
        double sum = 0.0;
        for (auto& x : f[i]) sum += (x = u(gen));
        for (auto& x : f[i]) x = std::round((x / sum + 0.05 * u(gen)) * 200.0) / 200.0;
        v[i] = u(gen) < 0.2 ? u(gen) : 0.0;
        if (v[i] == 0.0) feasible.push_back(f[i]);
      }
      archive.offer(batch_of(f, v));
    }
    std::set<Point> expected;
    for (const auto& p : feasible) {
      if (std::none_of(feasible.begin(), feasible.end(), [&](const Point& q) { return dominates(q, p); })) {
        expected.insert(p);
      }
    }
    EXPECT_TRUE(members_of(archive) == expected) << m << " objectives";
    EXPECT_EQ(archive.members().size(), expected.size()) << "duplicates admitted, " << m << " objectives";
    EXPECT_GT(expected.size(), 5u);
  }
}

TEST(ParetoArchive, ThinsByCrowdingKeepingTheEndsAndAnEvenSpread) {
  // 1001 points on the front f2 = 1 - f1 offered in a shuffled order, plus dominated points:
  // capacity 11 keeps both ends and, by removing the most crowded point each time, a spacing of
  // exactly 0.1 is not guaranteed, but no gap may exceed 3 / (capacity - 1).
  std::vector<Point> f;
  for (int i = 0; i <= 1000; ++i) f.push_back({i / 1000.0, 1.0 - i / 1000.0});
  for (int i = 0; i < 300; ++i) f.push_back({i / 300.0 + 0.01, 1.02 - i / 300.0});
  std::mt19937_64 gen(3);
  std::shuffle(f.begin(), f.end(), gen);
  ParetoArchive archive(11, 1, 2);
  for (std::size_t b = 0; b < f.size(); b += 100) {
    const std::vector<Point> part(f.begin() + static_cast<std::ptrdiff_t>(b),
                                  f.begin() + static_cast<std::ptrdiff_t>(std::min(f.size(), b + 100)));
    archive.offer(batch_of(part, std::vector<double>(part.size(), 0.0)));
  }
  const auto s = members_of(archive);
  ASSERT_EQ(s.size(), 11u);
  std::vector<double> f1;
  for (const auto& p : s) {
    EXPECT_NEAR(p[0] + p[1], 1.0, 1e-12);  // only front points survive
    f1.push_back(p[0]);
  }
  std::sort(f1.begin(), f1.end());
  EXPECT_DOUBLE_EQ(f1[0], 0.0);
  EXPECT_DOUBLE_EQ(f1[f1.size() - 1], 1.0);
  for (std::size_t i = 1; i < f1.size(); ++i) EXPECT_LE(f1[i] - f1[i - 1], 0.3) << i;
}

TEST(ParetoArchive, RejectsACapacityBelowTwo) {
  EXPECT_THROW(ParetoArchive(1, 1, 2), std::invalid_argument);
}
