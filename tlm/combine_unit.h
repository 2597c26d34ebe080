#pragma once
// The front-to-back frame's end, one unit beside the PEs as in pe_array.sv: from the back,
// each region's part and the part in front of it read from DRAM in one transaction, then
// hw::combine_unit over them (the merge unit's walk a step a clock over the union of the back
// window and the front window's gathering grid, the compositor putting the front part over
// each merged ray), the result written back over the front part. The parts lie in DRAM column
// by column, so both windows stream transposed, x for y.

// <tlm.h> first: the quantum keeper needs SystemC declared.
#include <tlm.h>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/tlm_quantumkeeper.h>

#include <systemc>

#include "tlm/design_point.h"
#include "tlm/frame_job.h"
#include "tlm/timed_channel.h"

namespace erp::tlm_model {

class CombineUnit : public sc_core::sc_module {
 public:
  tlm_utils::simple_initiator_socket<CombineUnit> dram;

  CombineUnit(sc_core::sc_module_name name, const DesignPoint& design);
  // From `ready`, when every part is in DRAM: returns when part 0, the baseplane, is written
  // back. `busy` gains the clocks the unit walked.
  sc_time combine(const FrameJob& job, sc_time ready, tlm_utils::tlm_quantumkeeper& qk,
                  sc_time& busy);

 private:
  const DesignPoint& design_;
  const sc_time period_;
};

}  // namespace erp::tlm_model
