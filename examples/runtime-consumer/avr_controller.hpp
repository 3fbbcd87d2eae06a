#pragma once
// The voltage regulator's control law as the firmware calls it: once per sample period, with the
// voltage error in per unit, returning the field-voltage command in per unit. Only the .cpp sees
// the emitted table, so a new design means recompiling one file.
#include "common/runtime/controller.hpp"

class AvrController {
 public:
  AvrController();
  // e_pu = reference - measured terminal voltage; the command is within the design's limits.
  float step(float e_pu) { return law_.step(e_pu); }
  // Bumpless start from the command that is applied now (e.g. the manual regulator's).
  void start(float command_pu, float e_pu) { law_.start(command_pu, e_pu); }
  bool faulted() const { return law_.faulted(); }

 private:
  fopid::runtime::Controller<fopid::runtime::Float32> law_;
};
