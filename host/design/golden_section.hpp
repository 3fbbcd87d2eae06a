#pragma once
// Golden-section search for the minimum of a unimodal f on [a, b]: each step shrinks the bracket
// to 0.618 of its width and costs one evaluation. Used on a bracket of two grid steps around the
// best grid point (sensitivity peak, noise-gain peak), where 24 steps leave 1e-5 of it.
namespace fopid::design {

struct GoldenSectionResult {
  double x;      // the better of the last two probes
  double value;  // f(x)
};

template <class F>
GoldenSectionResult golden_section_min(F f, double a, double b, int steps) {
  constexpr double kInvPhi = 0.6180339887498949;
  double x1 = b - kInvPhi * (b - a), x2 = a + kInvPhi * (b - a);
  double f1 = f(x1), f2 = f(x2);
  for (int k = 0; k < steps; ++k) {
    if (f1 < f2) {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - kInvPhi * (b - a);
      f1 = f(x1);
    } else {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + kInvPhi * (b - a);
      f2 = f(x2);
    }
  }
  return f1 < f2 ? GoldenSectionResult{x1, f1} : GoldenSectionResult{x2, f2};
}

}  // namespace fopid::design
