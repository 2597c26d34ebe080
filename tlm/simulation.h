#pragma once
// erp sim: the structural model of the array (pe_array.h) over one frame or an orbit of frames
// in one elaboration. The host quantises each frame's plan into registers and tables as for the
// golden model, uploads the volume once, and warps each baseplane the array returns with the
// reference warp. The report follows the schema of ARCHITECTURE.md (report.h).

#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "host/golden_frame.h"
#include "tlm/design_point.h"
#include "tlm/frame_job.h"
#include "tlm/pe_array.h"

namespace erp::tlm_model {

struct SimOptions {
  hw::PipelineParams params = hw::kDefaultPipeline;  // the design point, options applied
  int orbit = 1;  // frames, the eye turning about the look-at point round the up axis
  // Each elevation (degrees, eye raised towards up) gets the orbit's frames; none: just 0.
  std::vector<double> elevations_deg;
  double target_fps = 0;         // for the bandwidth needed at a target rate (0: none)
  double stall_probability = 0;  // per scanline burst, a compositor stalls (back-pressure)
  unsigned long long seed = 1;
  FaultPlan::Kind fault = FaultPlan::Kind::kNone;
  std::map<std::string, long long> capacity_bits;  // overrides of a structure's bits_each
  std::string trace_path;                          // VCD, or empty
  std::function<void(int frame, int frames, int slice, int slices)> progress;
};

struct SimFrame {
  ViewSpec view;
  host::GoldenFrame frame;  // image, baseplane words and hashes, as the golden model's
  FrameCounters counters;
  int strips = 1;          // the strips the frame was cut into
  int strip_ray_rows = 0;  // the most ray rows any strip's region window held
};

struct SimResult {
  DesignPoint design;
  std::vector<SimFrame> frames;
  int uploads = 0;
  long long upload_bytes = 0;
  nlohmann::json report;
  double wall_seconds = 0;
};

// Throws InputError on a design point or view the model cannot take (a ray window beyond the
// compositing buffer's capacity, a fault that needs more PEs), and on a high-water mark past a
// capacity after the run.
SimResult run_simulation(const Scene& scene, const RenderOptions& options,
                         const hw::Formats& formats, const SimOptions& sim, ThreadPool& pool);

// The orbit's n-th view: `view`'s eye turned by 360 n / frames degrees about the look-at point,
// round the up axis.
ViewSpec orbit_view(const ViewSpec& view, int n, int frames);

// `view`'s eye raised by `elevation_deg` towards its up vector, about the look-at point, at the
// same distance (the axis: up x (eye - look-at)). 0 keeps the view.
ViewSpec elevated_view(const ViewSpec& view, double elevation_deg);

// Every frame of an orbit: for each elevation (in order; none: 0) the `frames` azimuths.
std::vector<ViewSpec> orbit_views(const ViewSpec& view, int frames,
                                  const std::vector<double>& elevations_deg);

}  // namespace erp::tlm_model
