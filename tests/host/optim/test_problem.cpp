#include "host/optim/problem.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "common/hosted/input_error.hpp"

namespace {

// The message of the bounds' error, "" when they are a valid box.
std::string bounds_error(const std::vector<double>& lower, const std::vector<double>& upper,
                         const std::vector<std::string>& names = {}) {
  try {
    fopid::optim::validate_bounds(lower, upper, names);
  } catch (const fopid::hosted::InputError& e) {
    EXPECT_EQ(e.field(), "bounds");
    return e.what();
  }
  return "";
}

}  // namespace

TEST(CheckBounds, AcceptsValidAndNamesTheBadVariable) {
  EXPECT_EQ(bounds_error({0, 0}, {1, 0}), "");
  EXPECT_NE(bounds_error({0, 2}, {1, 1}).find("variable 1"), std::string::npos);
  EXPECT_NE(bounds_error({0, 2}, {1, 1}).find("reversed"), std::string::npos);
  EXPECT_NE(bounds_error({0, 2}, {1, 1}, {"kp", "ki"}).find("ki bounds are reversed"), std::string::npos);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_NE(bounds_error({nan}, {1}).find("not finite"), std::string::npos);
  EXPECT_NE(bounds_error({0}, {inf}).find("not finite"), std::string::npos);
  EXPECT_NE(bounds_error({0}, {1, 2}), "");
  EXPECT_NE(bounds_error({}, {}), "");
}
