#pragma once
// What the PIL boards' safe state does after it has reported the fault on the console: end the
// QEMU run (the default: a faulting image fails its test instead of hanging), or reset the system
// like the watchdog of a real board would, so that a test can read the next boot's fault report.
namespace fopid::board::mps2 {

void reset_on_fault(bool on);

}  // namespace fopid::board::mps2
