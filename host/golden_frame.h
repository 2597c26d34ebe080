#pragma once
// A whole frame of the bit-exact golden model: the host quantises the plan, the golden
// composition renders the baseplane in fixed point, and the same float warp as the reference
// makes the image.

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "hls/golden/golden.h"
#include "host/registers.h"
#include "reference/frame.h"
#include "reference/warp.h"

namespace erp::host {

struct GoldenFrame {
  Frame frame;  // baseplane as floats (word / 2^accum_bits), image, stats, times
  hw::RayWindow baseplane_words;
  // The content hashes, computed when asked for (a frame that is only timed or displayed does
  // not pay for them): FNV-1a over the baseplane words, and over the 8-bit RGB image.
  std::uint64_t baseplane_hash() const;
  std::uint64_t image_hash() const;
  // With a record: the registers and tables the frame ran with, for replays.
  std::shared_ptr<hw::FrameRegisters> registers;
  std::shared_ptr<hw::ShaderTables> tables;
};

// `record`, when given, receives every kernel's streams (the frame then runs single-threaded).
GoldenFrame render_golden_frame(const Scene& scene, const RenderOptions& options,
                                const hw::Formats& formats, ThreadPool& pool,
                                hw::StageRecord* record = nullptr);

// The golden baseplane of `regs`: every region through the frame engine, slices from `ring` in
// processing order, rows across `pool`; per-slice stats and samples into `result`.
hw::RayWindow render_baseplane(const hw::FrameRegisters& regs, const hw::ShaderTables& tables,
                               SliceRing& ring, ThreadPool& pool, RenderResult& result,
                               hw::StageRecord* record = nullptr);

// From baseplane words (already in g.baseplane_words) to the frame: the float baseplane
// (word / 2^accum_bits) and the reference warp.
void finish_golden_frame(GoldenFrame& g, const FrameSetup& setup, const hw::Formats& formats,
                         ThreadPool& pool, WarpFilter filter = WarpFilter::kFootprintTent);

// {"baseplane_fnv1a64": ..., "image_rgb8_fnv1a64": ...} as hex strings.
nlohmann::json content_hash_json(const GoldenFrame& g);

// FNV-1a, 64 bit: a content hash for stats and regressions.
std::uint64_t fnv1a(const void* data, std::size_t bytes,
                    std::uint64_t seed = 1469598103934665603ull);

}  // namespace erp::host
