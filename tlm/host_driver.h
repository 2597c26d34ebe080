#pragma once
// The host driver as an initiator: loads the volume into volume memory, writes the frame
// registers and tables into the control block, starts the frame, waits for DONE, and reads
// the baseplane back for the warp.

#include <tlm_utils/simple_initiator_socket.h>

#include <systemc>
#include <tlm>
#include <vector>

#include "hls/golden/golden.h"
#include "tlm/control_block.h"

namespace erp::tlm_model {

class HostDriver : public sc_core::sc_module {
 public:
  tlm_utils::simple_initiator_socket<HostDriver> memory, control, baseplane;

  SC_HAS_PROCESS(HostDriver);
  HostDriver(sc_core::sc_module_name name, const hw::VoxelMemory& volume,
             std::vector<std::uint32_t> frame_words, std::vector<std::uint32_t> table_words,
             std::size_t baseplane_rays, ControlBlock& block);

  const std::vector<hw::Rgba16>& baseplane_words() const { return baseplane_words_; }

 private:
  void run();
  void transfer(tlm_utils::simple_initiator_socket<HostDriver>& socket, tlm::tlm_command command,
                std::uint64_t address, void* data, std::size_t bytes, sc_core::sc_time& delay);

  const hw::VoxelMemory& volume_;
  std::vector<std::uint32_t> frame_words_, table_words_;
  std::vector<hw::Rgba16> baseplane_words_;
  ControlBlock& block_;
};

}  // namespace erp::tlm_model
