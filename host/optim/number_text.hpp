#pragma once
// A number in an error message as a person writes it (0.8, 1e-05), not std::to_string's 0.800000.
#include <sstream>
#include <string>

namespace fopid::optim {

inline std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace fopid::optim
