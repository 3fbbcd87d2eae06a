#pragma once
// --approx, --order N, --band WB,WH and --no-split as the design core's approximation options.
// The list is parsed here (UsageError naming --band); order and band are checked by the design
// library whatever the method, so that a bad --order is refused even with --approx exact.
#include <string>

#include "host/design/fractional.hpp"

namespace fopid::cli {

design::ApproxOptions approx_from_args(design::Approx method, int order, const std::string& band,
                                       bool split_integer = true);

}  // namespace fopid::cli
