#pragma once
// --order N and --band WB,WH as the FOMCON Oustaloup options of a realised controller.
// Throws UsageError naming the option.
#include <string>

#include "host/design/fractional.hpp"

namespace fopid::cli {

design::ApproxOptions oustaloup_from_args(int order, const std::string& band);

}  // namespace fopid::cli
