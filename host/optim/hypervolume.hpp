#pragma once
// Exact hypervolume of a 2-objective point set (minimisation) with respect to a reference point:
// the area of the union of boxes [f1, r1] x [f2, r2] over points that strictly dominate r.
// O(N log N): sort by f1, sweep keeping the lowest f2 seen.  No approximation.
#include <array>
#include <vector>

namespace fopid::optim {

using Point2 = std::array<double, 2>;

double hypervolume_2d(std::vector<Point2> points, Point2 reference);

// Same for three objectives: the volume of the union of boxes [f1, r1] x [f2, r2] x [f3, r3].
// Slicing along f3: between consecutive f3 values the section is the 2-D hypervolume of the
// points at or below the slice, O(N^2 log N). No approximation.
using Point3 = std::array<double, 3>;
double hypervolume_3d(std::vector<Point3> points, Point3 reference);

}  // namespace fopid::optim
