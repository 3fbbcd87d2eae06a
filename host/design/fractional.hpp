#pragma once
// Fractional operators s^alpha: exact evaluation and the two rational approximations we support.
//
// Conventions (named in --help and in every output that uses them):
//  * oustaloup(): FOMCON's oustafod. Order N gives 2N+1 real zero/pole pairs on [wb, wh]:
//      zero_k = wb (wh/wb)^((k + N + (1 - alpha)/2) / (2N + 1)),
//      pole_k = wb (wh/wb)^((k + N + (1 + alpha)/2) / (2N + 1)),  k = -N..N,  gain wh^alpha.
//    DC gain wb^alpha, high-frequency gain wh^alpha. Measured error for alpha = 0.5, N = 5 on
//    [1e-2, 1e2]: -0.56 deg at 1 rad/s, about -2.8 deg one decade inside the band edges, about
//    -12 deg at half a decade and -22.5 deg at the edges (tests/host/design/test_fractional.cpp).
//  * refined_oustaloup(): Xue & Chen's modified filter (new_fod in FOMCON, 2N+1 pairs), b = 10, d = 9:
//      (d wh / b)^alpha * (d s^2 + b wh s) / (d (1 - alpha) s^2 + b wh s + d alpha) * oustaloup zpk
//    with unity Oustaloup gain. Defined for 0 < alpha < 1 only (the quadratic has a right-half-plane
//    root otherwise). Its numerator contains a zero at s = 0, returned here as a zero at 0 rad/s.
//  * split_integer (default): s^alpha = s^n * s^f with n = floor(alpha), f = alpha - n in [0, 1); only
//    s^f is approximated, as FOMCON and ninteger do. Without the split the operator is approximated
//    directly, which loses the pure integrator of s^-lambda and is grossly wrong for |alpha| > 1.
#include <complex>
#include <string>
#include <vector>

namespace fopid::design {

// H(s) = gain * prod(s + zeros_rad_s[i]) / prod(s + poles_rad_s[i]); the corner frequencies are
// real and non-negative (a corner of 0 is a pure s factor).
struct RealZpk {
  std::vector<double> zeros_rad_s;
  std::vector<double> poles_rad_s;
  double gain = 1.0;

  std::complex<double> at(std::complex<double> s) const;
  std::complex<double> response(double w_rad_s) const;  // at s = j w
};

RealZpk oustaloup(double alpha, int order, double wb_rad_s, double wh_rad_s);
RealZpk refined_oustaloup(double alpha, int order, double wb_rad_s, double wh_rad_s,
                          double b = 10.0, double d = 9.0);

enum class Approx { exact, oustaloup, refined };

struct ApproxOptions {
  Approx method = Approx::exact;
  int order = 5;              // FOMCON's N: 2N+1 zero/pole pairs per operator
  double wb_rad_s = 1e-2;     // the paper's band
  double wh_rad_s = 1e2;
  bool split_integer = true;  // approximate only the fractional part of each exponent
};

inline constexpr int kMinOrder = 1;
inline constexpr int kMaxOrder = 20;

// Throws InputError naming the field (order, band) unless kMinOrder <= order <= kMaxOrder and
// 0 < wb < wh, all finite: the one check of an approximation's order and band.
void validate_band(int order, double wb_rad_s, double wh_rad_s);

// Throws InputError naming the field (order, band, split_integer with the refined method).
void validate(const ApproxOptions& options);

const char* to_string(Approx method);
Approx approx_from_string(const std::string& name);  // throws InputError

// One sentence naming the convention in force, for --help, text and JSON output.
std::string describe(const ApproxOptions& options);

// s^alpha as realised under some options: s^integer_power * prod(factors), or, when exact is set,
// the exact (principal-branch) s^alpha.
struct FractionalPower {
  double alpha = 0.0;
  bool exact = true;
  int integer_power = 0;
  std::vector<RealZpk> factors;  // corners all > 0 (zeros at the origin are moved to integer_power)
  std::complex<double> exact_unit{1.0, 0.0};  // j^alpha, cached for the exact response

  std::complex<double> at(std::complex<double> s) const;
  std::complex<double> response(double w_rad_s) const;
};

FractionalPower realise_power(double alpha, const ApproxOptions& options);

// Exact (j w)^alpha on the principal branch.
std::complex<double> exact_power_response(double alpha, double w_rad_s);

}  // namespace fopid::design
