#pragma once
// erp cosim --rtl array: the whole array (hls/rtl/pe_array.sv: distributor, P PEs, ring, ray
// stepping, migration, resample lanes) as one Verilated SystemC model behind the structural
// model's ports. The host driver uploads the volume into the TLM DRAM and writes the frame
// registers and tables into the control block; the TLM slice fetcher reads every slice from
// DRAM in the design's layout. The array adapter writes the registers into the RTL, starts it
// (ap_ctrl_hs), plays the fetched slices onto its slice path P voxels a clock (no beat before
// DRAM has delivered it, and at --pin-rate), and once ap_done reads the baseplane out of the
// PEs' banks into DRAM, where the host driver reads it back and warps it as every model does.

#include <nlohmann/json.hpp>
#include <string>

#include "erp/pipeline.h"
#include "host/golden_frame.h"
#include "reference/frame.h"

namespace erp::cosim {

struct ArrayCosimOptions {
  hw::PipelineParams params = hw::kDefaultPipeline;  // the design point, options applied
  double pin_rate = 1;  // each cycle the slice path offers a beat with this probability
  unsigned long long seed = 1;
  std::string trace_path;  // VCD of the array's outer pins, or empty
  // Verification aids, near the eye, so the frame must change: one bit of one buffer-bank ray
  // flips (through the banks' host port, the array held at the slice barrier), or one bit of
  // one migrating ray on the wire from PE 0 to PE 1 (pe_array.sv's forced link word).
  enum class Fault { kNone, kBank, kLink };
  Fault fault = Fault::kNone;
};

struct ArrayCosimResult {
  host::GoldenFrame frame;   // image, baseplane words and hashes, as the golden model's
  long long cycles = 0;      // ap_start to the baseplane in DRAM
  long long rtl_cycles = 0;  // clocked in all, with the register writes and the readout
  double rtl_seconds = 0;    // wall time of the co-simulation: model, adapter, DRAM and host
  nlohmann::json report;
};

// Throws InputError on what the verilated array cannot take (front to back, a P it is not built
// for, other widths, slices or windows beyond its banks) before anything runs.
ArrayCosimResult run_array_cosim(const Scene& scene, const RenderOptions& options,
                                 const hw::Formats& formats, const ArrayCosimOptions& opts,
                                 ThreadPool& pool);

}  // namespace erp::cosim
