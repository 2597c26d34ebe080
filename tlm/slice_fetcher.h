#pragma once
// The slice fetcher: per slice in processing order, the render frame's slice z as bursts of the
// volume's one DRAM layout (the address generator maps render (x, y, z) to the uploaded
// volume's index axes; the volume is never transposed). The linear layout reads each slice's
// runs directly; the bricked layout reads a slab of whole bricks (brick_voxels slices) into
// the slab buffer and serves its slices from there.

#include <tlm_utils/simple_initiator_socket.h>
// <tlm.h> first: the quantum keeper needs SystemC declared.
#include <tlm.h>
#include <tlm_utils/tlm_quantumkeeper.h>

#include <memory>
#include <systemc>
#include <vector>

#include "hls/golden/golden.h"
#include "host/sections.h"
#include "tlm/design_point.h"
#include "tlm/dram.h"
#include "tlm/slice_stream.h"
#include "tlm/timed_channel.h"
#include "tlm/volume_layout.h"

namespace erp::tlm_model {

struct FetcherCounters {
  long long slices = 0, slabs = 0, voxels = 0;
  long long slab_high_water_bits = 0;
  sc_time busy;  // from the first request to the last slice handed on
};

class SliceFetcher : public sc_core::sc_module {
 public:
  tlm_utils::simple_initiator_socket<SliceFetcher> dram;

  SC_HAS_PROCESS(SliceFetcher);
  SliceFetcher(sc_core::sc_module_name name, const DesignPoint& design, const VolumeLayout& layout,
               TimedFifo<SliceStream>& out);

  // Starts a frame at `start`: the registers say which axis and order; `rows`, per slice in
  // processing order, the rows a strip reads (empty: every row of every slice).
  void begin_frame(const hw::FrameRegisters* regs, const sc_time& start, long long slice_base,
                   std::vector<host::RowSpan> rows = {});
  // The distributor's readiness per slice: each DRAM read is timed to it.
  void set_path(TimedSignal* ready_for) { ready_for_ = ready_for; }
  const FetcherCounters& counters() const { return counters_; }

 private:
  void run();
  // Reads runs from DRAM into `data` (one gather transaction); returns when the last byte is in.
  sc_time read(std::vector<Gather::Run> runs, std::uint64_t bytes, std::vector<unsigned char>& data,
               tlm_utils::tlm_quantumkeeper& qk);
  void index_of(int x, int y, int z, int out[3]) const;
  // Whether brick (by volume brick coordinates) holds any of render rows `rows`.
  bool brick_in_rows(const int brick[3], const host::RowSpan& rows) const;

  const DesignPoint& design_;
  const VolumeLayout& layout_;
  TimedFifo<SliceStream>& out_;
  const hw::FrameRegisters* regs_ = nullptr;
  sc_time start_;
  long long slice_base_ = 0;
  std::vector<host::RowSpan> rows_;
  TimedSignal* ready_for_ = nullptr;
  sc_core::sc_event go_;
  FetcherCounters counters_;
  std::vector<unsigned char> slab_;     // bricked: the current slab's bricks, brick by brick
  std::vector<long long> slab_offset_;  // per brick of the volume: its place in slab_, or -1
  int slab_id_ = -1;
};

}  // namespace erp::tlm_model
