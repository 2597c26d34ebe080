#pragma once
// The array around the PEs: the slice fetcher and distributor, P PE modules, the ring of links
// between them, the slice sequencer and, on START from the control block, each frame's job
// handed to every unit; DONE when the last PE has written the frame's result to DRAM.

// <tlm.h> first: the quantum keeper needs SystemC declared.
#include <tlm.h>
#include <tlm_utils/tlm_quantumkeeper.h>

#include <functional>
#include <memory>
#include <systemc>
#include <vector>

#include "tlm/combine_unit.h"
#include "tlm/control_block.h"
#include "tlm/distributor.h"
#include "tlm/dram.h"
#include "tlm/pe.h"
#include "tlm/ring.h"
#include "tlm/slice_fetcher.h"
#include "tlm/slice_sequencer.h"

namespace erp::tlm_model {

// One frame's measurements, read when it is DONE.
struct FrameCounters {
  sc_time start, end;
  long long samples = 0;
  DramCounters dram;
  FetcherCounters fetcher;
  DistributorCounters distributor;
  std::vector<LinkCounters> links;
  int max_hop = 0;
  long long non_neighbour_words = 0;
  std::vector<PeCounters> pes;
  std::map<std::string, long long> high_water_bits;  // largest over PEs, per structure
  std::map<std::string, long long> fifo_high_water;  // entries, per stage FIFO
  bool fault_fired = false;
  long long missing_columns = 0, stray_columns = 0;
  std::vector<sc_time> slice_ends;  // per slice, when the last PE had composited it
  sc_time combine;                  // front to back: the combine unit's walks
};

class PeArray : public sc_core::sc_module {
 public:
  SC_HAS_PROCESS(PeArray);
  PeArray(sc_core::sc_module_name name, const DesignPoint& design, const VolumeLayout& layout,
          ControlBlock& control, Dram& dram);

  // Set before each START: the run's verification aids and back-pressure, where each region's
  // part lies in DRAM, and what to call when a frame is DONE.
  FaultPlan fault;
  double stall_probability = 0;
  unsigned long long seed = 1;
  std::function<std::vector<std::uint64_t>(const hw::FrameRegisters&)> part_bases;
  std::function<void(int frame, const FrameCounters&)> on_done;
  std::function<void(int slice, int slices)> progress;

  int pes() const { return design_.pes; }
  // The VCD's signals: the slice PE 0 has composited and the samples it has taken.
  void trace(sc_core::sc_trace_file* file);

 private:
  void control_thread();

  const DesignPoint& design_;
  ControlBlock& control_;
  Dram& dram_;
  TimedFifo<SliceStream> stream_;
  SliceFetcher fetcher_;
  std::unique_ptr<Ring> ring_;
  SliceSequencer sequencer_;
  Barrier part_barrier_;  // front to back: every PE's region part out before the lanes start
  CombineUnit combine_;
  std::vector<std::unique_ptr<Pe>> pes_;
  std::unique_ptr<Distributor> distributor_;
  std::unique_ptr<FrameJob> job_;
  std::unique_ptr<hw::FrameRegisters> regs_;
  std::unique_ptr<hw::ShaderTables> tables_;
  long long table_bits_ = 0;  // what the frame's table load wrote into each PE's tables
  int frame_ = 0, jobs_ = 0;  // frames, and strips of frames, started
  long long slices_done_ = 0;
  sc_core::sc_signal<int> slice_{"slice"};
  sc_core::sc_signal<double> samples_{"samples"};
};

}  // namespace erp::tlm_model
