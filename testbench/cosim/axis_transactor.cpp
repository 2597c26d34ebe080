#include "testbench/cosim/axis_transactor.h"

namespace erp::cosim {

long long clock_lanes(const std::vector<Lane*>& lanes, const sc_core::sc_time& period) {
  const sc_core::sc_time half = period / 2;
  std::vector<Lane*> resetting;
  for (Lane* l : lanes) {
    if (l->in_reset) resetting.push_back(l);
  }
  for (int i = 0; i < 4 && !resetting.empty(); ++i) {
    for (Lane* l : resetting) {
      l->reset_n.write(false);
      l->drive_idle();
      l->clock.write(false);
    }
    sc_core::wait(half);
    for (Lane* l : resetting) l->clock.write(true);
    sc_core::wait(half);
  }
  for (Lane* l : resetting) {
    l->reset_n.write(true);
    l->in_reset = false;
  }

  long long limit = 1000;
  for (Lane* l : lanes) limit += 64 * static_cast<long long>(l->burst_beats());
  long long cycles = 0;
  std::vector<Lane*> active;
  while (true) {
    active.clear();
    for (Lane* l : lanes) {
      if (!l->finished()) active.push_back(l);
    }
    if (active.empty()) break;
    if (cycles++ > limit) {
      throw std::runtime_error("RTL " + active.front()->name() + " stopped responding after " +
                               std::to_string(cycles) + " cycles");
    }
    // Low half: new inputs settle through the models' combinational paths; edge() counts the
    // handshakes the rising edge then registers.
    for (Lane* l : active) {
      l->drive();
      l->clock.write(false);
    }
    sc_core::wait(half);
    for (Lane* l : active) l->edge();
    for (Lane* l : active) l->clock.write(true);
    sc_core::wait(half);
  }
  return cycles;
}

}  // namespace erp::cosim
