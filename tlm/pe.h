#pragma once
// One processing element, instantiated P times. Its units are processes joined by FIFOs:
//   load      column banks <- distributor; neighbour columns over the ring; the gradient unit
//             (central differences of the slice before, streamed as the next slice arrives)
//   stepper   every window ray's position on each slice (the region registers); which ray
//             columns this PE owns (rule 3: the footprint's base voxel column mod P)
//   sampler   bilinear samples and gradients from its own columns and the neighbour's
//   shader    classification, Phong, the transparency test
//   compositor  the termination test and "over" into its compositing-buffer bank; between
//             slices the ray columns that change owner move over the ring; between regions
//             its resampler lane merges (b2f) or splits (f2b)
// The arithmetic is the hls/ kernels'; the timing is each unit's II and latency over the
// stamps its inputs carry.

#include <tlm_utils/simple_initiator_socket.h>
// <tlm.h> first: the quantum keeper needs SystemC declared.
#include <tlm.h>
#include <tlm_utils/tlm_quantumkeeper.h>

#include <array>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <systemc>
#include <vector>

#include "hls/golden/golden.h"
#include "tlm/design_point.h"
#include "tlm/dram.h"
#include "tlm/frame_job.h"
#include "tlm/pe_messages.h"
#include "tlm/ray_bank.h"
#include "tlm/ring.h"
#include "tlm/slice_sequencer.h"
#include "tlm/slice_stream.h"
#include "tlm/timed_channel.h"

namespace erp::tlm_model {

// One slice as the stepper sees it: every window ray's position along each axis, the
// in-volume run, and which PE holds each window column.
struct SlicePlan {
  int index = 0, z = 0, region = 0;
  bool first_of_region = false;
  std::vector<hw::AxisPosition> x, y;
  int x_first = 0, x_last = -1, y_first = 0, y_last = -1;
  std::vector<std::int8_t> owner;  // per window column
  std::vector<int> own;            // this PE's in-volume columns, in order
};
using PlanPtr = std::shared_ptr<const SlicePlan>;

// A scanline of a PE's rays through its stages; `end` closes a slice.
struct RowBurst {
  PlanPtr plan;
  int ky = 0;
  bool end = false;
};
struct SampleBurst {
  PlanPtr plan;
  int ky = 0;
  bool end = false;
  std::vector<std::uint16_t> samples;
  std::vector<Gradient> gradients;
};
struct ColourBurst {
  PlanPtr plan;
  int ky = 0;
  bool end = false;
  std::vector<hw::Rgba16> colours;
  std::vector<std::uint8_t> transparent;
};

struct PeCounters {
  long long samples = 0, rays_issued = 0, injected_stall_cycles = 0;
  sc_time busy;  // the sampler issuing rays
  // What the PE waited on: the sampler for its banks (the slice path), for the other PEs (the
  // slice barrier) and for room downstream; the compositor for rays arriving over the ring.
  sc_time wait_banks, wait_barrier, wait_downstream, wait_links;
  sc_time waiting() const { return wait_banks + wait_barrier + wait_downstream; }
  sc_time done;  // the PE's last write of the frame
  // Per slice, when its last ray was composited (before the columns moving into the next).
  std::vector<sc_time> slice_composited;
  std::map<std::string, long long> high_water_bits;
  sc_time resample;  // the resampler lane at region boundaries
  bool bank_fault_fired = false, owner_fault_fired = false;
  long long missing_columns = 0, stray_columns = 0;  // only after an injected fault
  int mailbox_high_water = 0, mailbox_capacity = 0;  // messages held at once, and the bound
};

class Pe : public sc_core::sc_module {
 public:
  tlm_utils::simple_initiator_socket<Pe> dram;
  TimedFifo<ColumnShare> shares;  // the distributor's port into the column banks
  TimedSignal bank_free;          // per slice (slice-path count): its column bank is free
  Mailbox<Message> mailbox;       // what the ring delivers here

  SC_HAS_PROCESS(Pe);
  Pe(sc_core::sc_module_name name, int id, const DesignPoint& design, Ring& ring,
     SliceSequencer& sequencer, Barrier& part_barrier);

  // `first`: the frame's first strip (the counters and marks start again).
  void begin_frame(const FrameJob* job, bool first = true);
  const PeCounters& counters() const { return counters_; }
  // Blocks until the PE has finished the frame; its finishing time.
  sc_time await_done(tlm_utils::tlm_quantumkeeper& qk);

 private:
  // Units (one SC_THREAD each).
  void load_thread();
  void stepper_thread();
  void sampler_thread();
  void shader_thread();
  void compositor_thread();
  // Waits for the next frame's job (each unit counts the frames it has done).
  void await_frame(int& done_frames, tlm_utils::tlm_quantumkeeper& qk);

  // stepper
  PlanPtr make_plan(int index, std::unique_ptr<hw::AxisStepper>& sx,
                    std::unique_ptr<hw::AxisStepper>& sy);
  int owner_of(const hw::AxisPosition& x) const;
  // compositor
  void begin_window(const SlicePlan& plan);
  // Sends ray columns (migrating, or taps) to their PEs, `sent` the rows' write-back; none
  // leaves before `listed`, when the issuer's scan has listed them (then the rows already
  // written back go a word a clock).
  void send_rows(std::map<int, Message> out, Stamp sent, sc_time listed = sc_core::SC_ZERO_TIME);
  // Between two slices of a region: the columns that change owner, out and in; the stamp of
  // what came in.
  Stamp migrate(const SlicePlan& before, const SlicePlan& after, Stamp sent, sc_time listed,
                tlm_utils::tlm_quantumkeeper& qk);
  // Between regions: the resampler lane's merge (b2f) or split (f2b) into the other bank;
  // when the new window is ready. The taps a neighbour reads leave as the region's last slice
  // is written back, `sent` (as migrating columns do), but not before the issuer's scan has
  // listed them, `listed`; the lane starts after it too.
  sc_time resample(const SlicePlan& before, const SlicePlan& after, Stamp sent, sc_time listed,
                   tlm_utils::tlm_quantumkeeper& qk);
  // A window out of the bank, a ray a clock, to DRAM as it is read: when the last ray was read
  // and when the write is done.
  struct PartOut {
    sc_time read, written;
  };
  // `baseplane`: region 0 to the frame's baseplane (the strip's rows of it), not to its part.
  PartOut write_columns(int region, bool baseplane, tlm_utils::tlm_quantumkeeper& qk);
  // Front to back, leaving a region: the opacity in front absorbs the region's part, and the
  // part goes to DRAM; `read` is when every PE's part has left the banks.
  PartOut end_region_f2b(int region, tlm_utils::tlm_quantumkeeper& qk);
  sc_time dram_access(tlm::tlm_command command, std::vector<Gather::Run> runs,
                      std::vector<unsigned char>& bytes, tlm_utils::tlm_quantumkeeper& qk);
  void note_high_water(const char* structure, long long bits);
  sc_time cycles(long long n) const { return n * period_; }

  const int id_;
  const DesignPoint& design_;
  Ring& ring_;
  SliceSequencer& sequencer_;
  Barrier& part_barrier_;
  const sc_time period_;
  const FrameJob* job_ = nullptr;
  int frame_seen_ = -1;
  sc_core::sc_event frame_event_;

  // Between the units.
  TimedFifo<RowBurst> rows_;
  TimedFifo<SampleBurst> samples_;
  TimedFifo<ColourBurst> colours_;
  TimedFifo<PlanPtr> plans_;  // stepper -> compositor
  TimedSignal ready_;         // per slice: its banks, neighbours and gradients are in
  TimedSignal sampled_;       // per slice: the sampler is done with its banks
  TimedSignal done_;          // the frame's end

  // Column banks (own voxel columns of up to three slices), neighbour columns, gradient planes
  // and the right neighbour's gradients; indexed by slot.
  // A slot holds rows [row0, row0 + rows) of a slice: all of them unsectioned, a strip's
  // otherwise.
  struct VoxelSlot {
    int index = -1, z = -1, row0 = 0, rows = 0;
    std::vector<std::uint16_t> v;  // column-major, this PE's columns
    // Where row y of column lx is, or -1 when the slot does not hold the row.
    long long at(int lx, int y) const {
      return y < row0 || y >= row0 + rows ? -1 : static_cast<long long>(lx) * rows + (y - row0);
    }
  };
  struct GradientPlane {
    int row0 = 0, rows = 0;
    std::vector<Gradient> g;
  };
  std::array<VoxelSlot, 3> own_;
  std::array<VoxelSlot, 2> left_;   // x - 1 of each own column
  std::array<VoxelSlot, 3> right_;  // x + 1, DesignPoint::right_column_slots() of them in use
  std::array<GradientPlane, 2> gradient_, right_gradient_;
  int columns_ = 0;  // this PE's voxel columns of a slice
  std::vector<sc_time> gradient_done_;

  hw::ShaderTables tables_;
  RayBank banks_[2];
  int bank_ = 0;  // the current region's bank
  std::mt19937_64 rng_;
  PeCounters counters_;
};

}  // namespace erp::tlm_model
