#include "host/cli/approx_args.hpp"

#include <fmt/format.h>

#include "host/cli/output_format.hpp"
#include "host/cli/usage_error.hpp"

namespace fopid::cli {

design::ApproxOptions approx_from_args(design::Approx method, int order, const std::string& band, bool split_integer) {
  const auto b = parse_number_list(band, "--band");
  if (b.size() != 2) throw UsageError(fmt::format("--band needs WB,WH, got {} values", b.size()));
  design::validate_band(order, b[0], b[1]);
  return {.method = method, .order = order, .wb_rad_s = b[0], .wh_rad_s = b[1], .split_integer = split_integer};
}

}  // namespace fopid::cli
