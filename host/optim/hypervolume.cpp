#include "host/optim/hypervolume.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace fopid::optim {

double hypervolume_2d(std::vector<Point2> points, Point2 reference) {
  std::erase_if(points, [&](const Point2& p) {
    return !(p[0] < reference[0] && p[1] < reference[1]) || !std::isfinite(p[0]) ||
           !std::isfinite(p[1]);
  });
  std::sort(points.begin(), points.end());
  double area = 0.0;
  double floor_f2 = reference[1];
  for (const auto& p : points) {
    if (p[1] < floor_f2) {
      area += (reference[0] - p[0]) * (floor_f2 - p[1]);
      floor_f2 = p[1];
    }
  }
  return area;
}

double hypervolume_3d(std::vector<Point3> points, Point3 reference) {
  std::erase_if(points, [&](const Point3& p) {
    for (std::size_t m = 0; m < 3; ++m) {
      if (!(p[m] < reference[m]) || !std::isfinite(p[m])) return true;
    }
    return false;
  });
  std::sort(points.begin(), points.end(), [](const Point3& a, const Point3& b) { return a[2] < b[2]; });
  double volume = 0.0;
  std::vector<Point2> section;
  for (std::size_t i = 0; i < points.size(); ++i) {
    section.push_back({points[i][0], points[i][1]});
    const double top = i + 1 < points.size() ? points[i + 1][2] : reference[2];
    if (top > points[i][2]) volume += hypervolume_2d(section, {reference[0], reference[1]}) * (top - points[i][2]);
  }
  return volume;
}

}  // namespace fopid::optim
