// Steps the controller with a constant 0.01 pu voltage error for one second of samples and prints
// the command at a few instants: what the firmware would send to the exciter.
#include <cstdio>

#include "avr_controller.hpp"

int main() {
  AvrController avr;
  const int report[] = {1, 2, 10, 100, 1000};
  int next = 0;
  for (int k = 1; k <= 1000; ++k) {
    const float u = avr.step(0.01f);
    if (k == report[next]) {
      std::printf("sample %4d: field command %.6f pu\n", k, static_cast<double>(u));
      ++next;
    }
  }
  return avr.faulted() ? 1 : 0;
}
