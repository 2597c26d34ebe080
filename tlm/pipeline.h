#pragma once
// The ER-Perspective pipeline, loosely timed: a slice fetcher and ray generator (one thread)
// streams scanlines of in-volume rays through a FIFO to an array of P processing elements
// (another thread), each sample -> shade -> composite at one ray per clock; the resampler
// runs between regions. The kernels are the golden model's, so the frame is bit-identical.
// Every stage counts what a VLSI estimate needs: bytes per memory and link, busy and stall
// cycles, buffer high-water marks.

#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>
#include <tlm_utils/tlm_quantumkeeper.h>

#include <functional>
#include <memory>
#include <ostream>
#include <random>
#include <systemc>
#include <tlm>
#include <vector>

#include "erp/pipeline.h"
#include "hls/golden/engine.h"
#include "tlm/control_block.h"
#include "tlm/stage_kernels.h"

namespace erp::tlm_model {

struct PipelineConfig {
  hw::PipelineParams params = hw::kDefaultPipeline;
  int pes = 1;
  int fifo_depth = 4;            // scanlines
  double stall_probability = 0;  // per scanline: the PE array stalls (random back-pressure)
  int max_stall_cycles = 64;
  unsigned long long seed = 1;
  // Called by the PE array as each slice starts: slices done, slices in the frame.
  std::function<void(int, int)> progress;
  // Co-simulation: run every kernel burst by burst through these (some of them RTL) instead of
  // the per-scanline golden model; the simulated time is then what the kernels take.
  StageKernels* kernels = nullptr;
};

// One FIFO beat: scanlines [row, row_end) of a prepared slice (one scanline, or in
// co-simulation the whole slice), or a region boundary marker.
struct Scanline {
  enum class Kind { kBeginRegion, kRow, kEndRegion, kFinish } kind = Kind::kRow;
  int region = 0;
  std::shared_ptr<const hw::SliceWork> work;
  int row = 0, row_end = 0;
};
std::ostream& operator<<(std::ostream& os, const Scanline& s);

struct PipelineCounters {
  long long samples = 0;              // samples the PEs composited
  long long slot_cycles = 0;          // PE slots spent (in-volume rays, terminated ones included)
  long long compute_cycles = 0;       // PE-array cycles on scanlines
  long long resample_cycles = 0;      // PE-array cycles in the resampler
  long long starved_cycles = 0;       // PE array waiting for the fetcher (memory bound)
  long long stall_cycles = 0;         // injected stalls (back-pressure tests)
  long long blocked_cycles = 0;       // fetcher waiting on a full FIFO
  std::vector<long long> pe_busy;     // per PE
  std::vector<long long> link_words;  // link p joins PE p and p+1 (mod P)
  long long migration_words = 0, merge_words = 0;
  int max_hop = 0;
  long long slice_fetches = 0, slice_bytes = 0;
  int slices_resident_max = 0;
  int fifo_max = 0;
  long long bank_rays_max = 0;  // largest compositing-buffer bank (rays) over the frame
  long long window_rays_max = 0;
  long long baseplane_bytes = 0;
  sc_core::sc_time start_time, end_time;
  // Co-simulation only: each kernel's bursts, and the shader table load.
  StageTallies stages{};
  long long table_cycles = 0;
};

class Pipeline : public sc_core::sc_module {
 public:
  tlm_utils::simple_initiator_socket<Pipeline> memory;       // volume memory reads
  tlm_utils::simple_target_socket<Pipeline> baseplane_port;  // the host reads the baseplane
  sc_core::sc_signal<int> fifo_level{"fifo_level"};
  sc_core::sc_signal<int> current_slice{"current_slice"};
  sc_core::sc_signal<double> samples_done{"samples_done"};

  SC_HAS_PROCESS(Pipeline);
  Pipeline(sc_core::sc_module_name name, ControlBlock& control, const PipelineConfig& config);

  const PipelineCounters& counters() const { return counters_; }
  const hw::FrameRegisters& registers() const { return regs_; }
  double clock_period_ns() const { return 1e3 / config_.params.clock_mhz; }

 private:
  void fetcher();
  void pe_array();
  void fetch_slice(int z, tlm_utils::tlm_quantumkeeper& qk);
  // The TLM model's cycles for a scanline and for a region boundary (with their traffic).
  long long account_row(const hw::SliceWork& work, int row);
  long long account_resample(int region);
  void step_region(const hw::RegionRegisters& r, int slices, std::vector<StepperBurst>& axes,
                   tlm_utils::tlm_quantumkeeper& qk);
  void merge_through_kernels(const std::vector<hw::MergeWindow>& windows, hw::Rgba16* rays);
  void record_banks();
  void baseplane_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);
  sc_core::sc_time cycles(long long n) const {
    return sc_core::sc_time(n * clock_period_ns(), sc_core::SC_NS);
  }

  ControlBlock& control_;
  PipelineConfig config_;
  sc_core::sc_fifo<Scanline> scanlines_;
  hw::FrameRegisters regs_;
  std::unique_ptr<hw::ShaderTables> tables_;
  hw::VoxelMemory slices_;  // slice-buffer contents, at their z (only fetched slices are filled)
  std::unique_ptr<hw::FrameEngine> engine_;
  std::vector<int> resident_;       // slices held in the slice buffer
  std::vector<signed char> owner_;  // PE owning each ray of the current window (-1: none yet)
  int owner_region_ = -1;
  std::vector<hw::Rgba16> baseplane_;
  PipelineCounters counters_;
  std::mt19937_64 rng_;
  int slices_done_ = 0;
  sc_core::sc_event frame_loaded_;
  std::unique_ptr<StageRunner> runner_;              // co-simulation
  tlm_utils::tlm_quantumkeeper* pe_time_ = nullptr;  // the PE array's, for the resampler
};

}  // namespace erp::tlm_model
