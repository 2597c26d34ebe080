#pragma once
// The host driver as an initiator: uploads the volume into DRAM once, in the design's layout
// (rule 6: never again for a view); then for each frame writes the frame registers and tables
// into the control block, starts it, waits for DONE, and reads the baseplane back from DRAM.

#include <tlm_utils/simple_initiator_socket.h>

#include <systemc>
#include <tlm>
#include <vector>

#include "hls/golden/golden.h"
#include "tlm/control_block.h"
#include "tlm/volume_layout.h"

namespace erp::tlm_model {

struct HostFrame {
  std::vector<std::vector<std::uint32_t>> section_words;  // each strip's image
  std::vector<std::uint32_t> table_words;
  int columns = 0, rows = 0;            // the baseplane window
  std::uint64_t baseplane_address = 0;  // where the array leaves it, column by column
};

struct HostCounters {
  int uploads = 0;
  long long upload_bytes = 0;
};

class HostDriver : public sc_core::sc_module {
 public:
  tlm_utils::simple_initiator_socket<HostDriver> dram, control;

  SC_HAS_PROCESS(HostDriver);
  // `volume` in index space (voxel_bits words, x fastest).
  HostDriver(sc_core::sc_module_name name, const hw::VoxelMemory& volume,
             const VolumeLayout& layout, std::vector<HostFrame> frames, int accum_bits,
             int ray_bytes, ControlBlock& block);

  const std::vector<std::vector<hw::Rgba16>>& baseplanes() const { return baseplanes_; }
  const HostCounters& counters() const { return counters_; }

 private:
  void run();
  void transfer(tlm_utils::simple_initiator_socket<HostDriver>& socket, tlm::tlm_command command,
                std::uint64_t address, void* data, std::size_t bytes, sc_core::sc_time& delay);

  const hw::VoxelMemory& volume_;
  const VolumeLayout& layout_;
  std::vector<HostFrame> frames_;
  int accum_bits_, ray_bytes_;
  ControlBlock& block_;
  std::vector<std::vector<hw::Rgba16>> baseplanes_;
  HostCounters counters_;
};

}  // namespace erp::tlm_model
