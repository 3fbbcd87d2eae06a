#include "host/optim/hypervolume.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <set>

using fopid::optim::Point2;

namespace {

// Brute force: compress coordinates; every grid cell is either entirely covered or not; a cell is
// covered when some point weakly dominates its lower-left corner.  O(N^3), exact.
double brute_force(const std::vector<Point2>& pts, Point2 r) {
  std::set<double> xs{r[0]}, ys{r[1]};
  for (const auto& p : pts) {
    if (p[0] < r[0]) xs.insert(p[0]);
    if (p[1] < r[1]) ys.insert(p[1]);
  }
  const std::vector<double> X(xs.begin(), xs.end()), Y(ys.begin(), ys.end());
  double area = 0.0;
  for (std::size_t i = 0; i + 1 < X.size(); ++i) {
    for (std::size_t j = 0; j + 1 < Y.size(); ++j) {
      bool covered = false;
      for (const auto& p : pts) covered = covered || (p[0] <= X[i] && p[1] <= Y[j]);
      if (covered) area += (X[i + 1] - X[i]) * (Y[j + 1] - Y[j]);
    }
  }
  return area;
}

}  // namespace

TEST(Hypervolume, MatchesBruteForceOnRandomSets) {
  std::mt19937_64 g(11);
  std::uniform_real_distribution<double> u(-0.2, 1.3);
  std::uniform_int_distribution<int> k(0, 5);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<Point2> pts(static_cast<std::size_t>(trial % 50));
    for (auto& p : pts) p = trial % 2 ? Point2{k(g) * 0.25, k(g) * 0.25} : Point2{u(g), u(g)};
    const Point2 r{1.1, 1.1};
    EXPECT_NEAR(fopid::optim::hypervolume_2d(pts, r), brute_force(pts, r), 1e-12) << trial;
  }
}

TEST(Hypervolume, HandValues) {
  EXPECT_DOUBLE_EQ(fopid::optim::hypervolume_2d({{0.0, 0.0}}, {1.0, 1.0}), 1.0);
  // Two boxes 2x1 and 1x2 overlapping in 1x1: 2 + 2 - 1 = 3.
  EXPECT_DOUBLE_EQ(fopid::optim::hypervolume_2d({{0.0, 1.0}, {1.0, 0.0}}, {2.0, 2.0}), 3.0);
  // Points on or beyond the reference contribute nothing.
  EXPECT_DOUBLE_EQ(fopid::optim::hypervolume_2d({{1.0, 0.0}, {3.0, -1.0}}, {1.0, 1.0}), 0.0);
  EXPECT_DOUBLE_EQ(fopid::optim::hypervolume_2d({}, {1.0, 1.0}), 0.0);
}

TEST(Hypervolume, DenseZdt1FrontApproachesAnalyticValue) {
  // Front f2 = 1 - sqrt(f1): HV(1.1, 1.1) = integral over [0,1] of (1.1 - (1 - sqrt f1)) + 0.1 * 1.1
  //                                      = 0.1 + 2/3 + 0.11 = 0.876667.
  std::vector<Point2> pts;
  const int n = 100000;
  for (int i = 0; i <= n; ++i) {
    const double f1 = static_cast<double>(i) / n;
    pts.push_back({f1, 1.0 - std::sqrt(f1)});
  }
  EXPECT_NEAR(fopid::optim::hypervolume_2d(pts, {1.1, 1.1}), 0.1 + 2.0 / 3.0 + 0.11, 1e-4);
}

// Three objectives against brute force: the grid spanned by every point's coordinates and the
// reference splits space into cells; a cell is dominated when some point is at or below its lower
// corner in every objective. Summing the dominated cells' volumes is exact and shares nothing
// with the slicing algorithm.
TEST(Hypervolume3d, MatchesTheCellDecompositionOnRandomSets) {
  std::mt19937_64 gen(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<fopid::optim::Point3> pts(static_cast<std::size_t>(5 + trial));
    for (auto& p : pts) {
      for (auto& x : p) x = std::round(u(gen) * 20.0) / 20.0;  // ties on purpose
    }
    const fopid::optim::Point3 ref{1.05, 1.0, 1.1};
    std::array<std::vector<double>, 3> axis;
    for (std::size_t m = 0; m < 3; ++m) {
      for (const auto& p : pts) axis[m].push_back(std::min(p[m], ref[m]));
      axis[m].push_back(ref[m]);
      std::sort(axis[m].begin(), axis[m].end());
      axis[m].erase(std::unique(axis[m].begin(), axis[m].end()), axis[m].end());
    }
    double brute = 0.0;
    for (std::size_t i = 0; i + 1 < axis[0].size(); ++i) {
      for (std::size_t j = 0; j + 1 < axis[1].size(); ++j) {
        for (std::size_t k = 0; k + 1 < axis[2].size(); ++k) {
          const bool dominated = std::any_of(pts.begin(), pts.end(), [&](const fopid::optim::Point3& p) {
            return p[0] <= axis[0][i] && p[1] <= axis[1][j] && p[2] <= axis[2][k];
          });
          if (dominated) {
            brute += (axis[0][i + 1] - axis[0][i]) * (axis[1][j + 1] - axis[1][j]) * (axis[2][k + 1] - axis[2][k]);
          }
        }
      }
    }
    EXPECT_NEAR(fopid::optim::hypervolume_3d(pts, ref), brute, 1e-12) << "trial " << trial;
  }
  // One point: a box.
  EXPECT_DOUBLE_EQ(fopid::optim::hypervolume_3d({{0.5, 0.25, 0.0}}, {1.0, 1.0, 1.0}), 0.5 * 0.75 * 1.0);
}
