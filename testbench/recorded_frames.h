#pragma once
// Real frames for the RTL benches to replay: the golden model renders the checker phantom
// (32^3, paper view) and a 32^3 crop of the Colin27 MRI (Debian mricron-data) and keeps every
// kernel's streams.

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "bench_scenes.h"
#include "host/golden_frame.h"

namespace erp::rtl {

struct RecordedFrame {
  std::string name;
  hw::StageRecord record;
  host::GoldenFrame frame;
};

inline std::vector<RecordedFrame> recorded_frames() {
  std::vector<RecordedFrame> frames;
  ThreadPool pool(1);
  auto record = [&](const std::string& name, const SceneRequest& request) {
    RecordedFrame f;
    f.name = name;
    const Scene scene = load_scene(request);
    f.frame = host::render_golden_frame(scene, {}, hw::kDefaultFormats, pool, &f.record);
    frames.push_back(std::move(f));
  };
  SceneRequest checker;
  checker.phantom = "checker:32";
  checker.width = checker.height = 64;
  record("checker:32", checker);

  if (auto mri = colin27_crop("recorded frames")) {
    mri->width = mri->height = 64;
    record("Colin27 crop 32^3", *mri);
  }
  for (const auto& f : frames) {
    std::printf(
        "recorded %s: %zu stepper runs, %zu slices, %zu shaded, %zu composited, %zu merged\n",
        f.name.c_str(), f.record.steppers.size(), f.record.slices.size(), f.record.shader_in.size(),
        f.record.compositor_in.size(), f.record.merge_in.size());
  }
  return frames;
}

}  // namespace erp::rtl
