#pragma once
// What the control block hands every unit when a frame starts: the decoded registers, where
// in DRAM the region parts and the baseplane go, and the run's verification aids.

#include <cstdint>
#include <functional>
#include <systemc>
#include <vector>

#include "hls/golden/golden.h"

namespace erp::tlm_model {

// Verification aids (erp sim --inject-fault): each breaks one thing the model carries, so a
// test can show the frame depends on it.
struct FaultPlan {
  enum class Kind { kNone, kLink, kBank, kOwner } kind = Kind::kNone;
  int slice = -1;  // the fault fires at this processing index or later
};

struct FrameJob {
  int frame = 0;
  const hw::FrameRegisters* regs = nullptr;
  const hw::ShaderTables* tables = nullptr;  // as decoded from the control block's table words
  sc_core::sc_time start;
  int slices = 0;                        // the render frame's nz, in processing order
  long long slice_base = 0;              // slices of the frames before: the slice path's count
  std::vector<int> region_of;            // per processing index
  std::vector<std::uint64_t> part_base;  // DRAM: each region's part (part 0: the baseplane)
  // Where the strip's rows of the baseplane go: window-local rows [rows_from, rows_from + rows)
  // of region 0 to rows from rows_to of a baseplane window_rows high at `baseplane`.
  struct BaseplaneOut {
    std::uint64_t baseplane = 0;
    int rows_from = 0, rows_to = 0, rows = 0, window_rows = 0;
    // Column kx's run of the strip's rows in DRAM.
    std::uint64_t address(int kx, int ray_bytes) const {
      return baseplane + (static_cast<std::uint64_t>(kx) * window_rows + rows_to) *
                             static_cast<unsigned>(ray_bytes);
    }
  } out;
  FaultPlan fault;
  double stall_probability = 0;
  int max_stall_cycles = 64;
  unsigned long long seed = 1;
  // PE 0's compositor after each slice: for progress and the trace.
  std::function<void(int slice, long long samples)> on_slice;
  int z_of(int index) const { return regs->front_to_back ? index : slices - 1 - index; }
};

// Each region's part (and the baseplane, region 0's) in DRAM from `first`, column by column,
// each on a burst boundary; the last entry is where they end.
inline std::vector<std::uint64_t> part_bases(const hw::FrameRegisters& regs, std::uint64_t first,
                                             int ray_bytes, int burst_bytes) {
  const auto burst = static_cast<std::uint64_t>(burst_bytes);
  std::vector<std::uint64_t> bases;
  std::uint64_t at = first;
  for (const hw::RegionRegisters& r : regs.regions) {
    bases.push_back(at);
    at += static_cast<std::uint64_t>(r.x.count) * r.y.count * static_cast<std::uint64_t>(ray_bytes);
    at = (at + burst - 1) / burst * burst;
  }
  bases.push_back(at);
  return bases;
}

}  // namespace erp::tlm_model
