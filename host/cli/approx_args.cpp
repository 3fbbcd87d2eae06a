#include "host/cli/approx_args.hpp"

#include <fmt/format.h>

#include "host/cli/output_format.hpp"
#include "host/cli/usage_error.hpp"

namespace fopid::cli {

design::ApproxOptions oustaloup_from_args(int order, const std::string& band) {
  design::ApproxOptions a;
  a.method = design::Approx::oustaloup;
  if (order < design::kMinOrder || order > design::kMaxOrder) {
    throw UsageError(fmt::format("--order {} is outside [{}, {}]", order, design::kMinOrder, design::kMaxOrder));
  }
  a.order = order;
  const auto b = parse_number_list(band, "--band");
  if (b.size() != 2 || !(b[0] > 0.0) || !(b[1] > b[0])) throw UsageError("--band needs WB,WH with 0 < WB < WH");
  a.wb_rad_s = b[0];
  a.wh_rad_s = b[1];
  return a;
}

}  // namespace fopid::cli
