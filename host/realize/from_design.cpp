#include "host/realize/from_design.hpp"

#include <fmt/format.h>

#include "host/design/input_error.hpp"

namespace fopid::realize {
namespace {

void append_factors(ContinuousBranch& b, const design::FractionalPower& op, const char* what) {
  if (op.exact && op.alpha != static_cast<double>(op.integer_power)) {
    throw design::InputError("approx", fmt::format("{}: an exact fractional operator cannot be realised; "
                                                   "use an Oustaloup approximation (`discrete` uses it)", what));
  }
  for (const auto& f : op.factors) {
    if (f.zeros_rad_s.size() != f.poles_rad_s.size()) {
      throw design::InputError(fmt::format("{}: the approximation has {} zeros and {} poles; the discrete "
                                           "realisation needs real zero/pole pairs (use the plain Oustaloup "
                                           "filter, not the refined one)",
                                           what, f.zeros_rad_s.size(), f.poles_rad_s.size()));
    }
    b.gain *= f.gain;
    b.zero_corners_rad_s.insert(b.zero_corners_rad_s.end(), f.zeros_rad_s.begin(), f.zeros_rad_s.end());
    b.pole_corners_rad_s.insert(b.pole_corners_rad_s.end(), f.poles_rad_s.begin(), f.poles_rad_s.end());
  }
}

}  // namespace

ContinuousController from_design(const design::ControllerModel& m, double rolloff_rad_s, double ts_s) {
  ContinuousController c;
  if (m.kp != 0.0) {
    ContinuousBranch p;
    p.name = "proportional";
    p.kind = BranchKind::proportional;
    p.gain = m.kp;
    c.branches.push_back(p);
  }
  if (m.integral.gain != 0.0) {
    const auto& op = m.integral.op;
    if (op.integer_power < -1 || op.integer_power > 0) {
      throw design::InputError(fmt::format("lambda = {} needs s^{}: the runtime realises one integrator "
                                           "(lambda in [0, 1])", -op.alpha, op.integer_power));
    }
    ContinuousBranch b;
    b.name = "integral";
    b.kind = op.integer_power == -1 ? BranchKind::integral : BranchKind::proportional;
    b.s_power = op.integer_power;
    b.gain = m.integral.gain;
    append_factors(b, op, "integral branch");
    c.branches.push_back(b);
  }
  if (m.derivative.gain != 0.0) {
    const auto& op = m.derivative.op;
    if (op.integer_power < 0 || op.integer_power > 1) {
      throw design::InputError(fmt::format("mu = {} needs s^{}: the runtime realises one differentiator "
                                           "(mu in [0, 2))", op.alpha, op.integer_power));
    }
    ContinuousBranch b;
    b.name = "derivative";
    b.kind = BranchKind::derivative;
    b.s_power = op.integer_power;
    b.gain = m.derivative.gain;
    append_factors(b, op, "derivative branch");
    if (b.s_power == 1) {
      b.rolloff_rad_s = rolloff_rad_s > 0.0 ? rolloff_rad_s : default_rolloff_rad_s(m.options.wh_rad_s, ts_s);
    }
    c.branches.push_back(b);
  }
  if (c.branches.empty()) throw design::InputError("all gains are zero: nothing to realise");
  return c;
}

}  // namespace fopid::realize
