#include "host/optim/problem.hpp"

#include <cmath>

#include "common/hosted/input_error.hpp"
#include "host/optim/number_text.hpp"

namespace fopid::optim {

void validate_bounds(const std::vector<double>& lower, const std::vector<double>& upper,
                     const std::vector<std::string>& names) {
  const auto fail = [](const std::string& what) { throw hosted::InputError("bounds", what); };
  if (lower.empty()) fail("no decision variables");
  if (lower.size() != upper.size()) fail("lower and upper have different sizes");
  for (std::size_t i = 0; i < lower.size(); ++i) {
    const std::string name = i < names.size() ? names[i] : "variable " + std::to_string(i);
    if (!std::isfinite(lower[i]) || !std::isfinite(upper[i])) fail(name + " bounds are not finite");
    if (lower[i] > upper[i]) {
      fail(name + " bounds are reversed (" + number_text(lower[i]) + " > " + number_text(upper[i]) + ")");
    }
  }
}

}  // namespace fopid::optim
