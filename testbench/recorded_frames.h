#pragma once
// Real frames for the RTL benches to replay: the golden model renders the checker phantom
// (32^3, paper view) and a 32^3 crop of the Colin27 MRI (Debian mricron-data) and keeps every
// kernel's streams.

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "host/golden_frame.h"
#include "reference/volume_io.h"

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

  const std::string ch2 = "/usr/share/mricron/templates/ch2.nii.gz";
  if (std::filesystem::exists(ch2)) {
    const Volume full = load_volume(ch2);
    Volume crop;
    crop.dims = {32, 32, 32};
    crop.natural_range = full.natural_range;
    crop.values.resize(crop.voxel_count());
    const int x0 = full.dims[0] / 2 - 16, y0 = full.dims[1] / 2 - 16, z0 = full.dims[2] / 2 - 16;
    for (int z = 0; z < 32; ++z) {
      for (int y = 0; y < 32; ++y) {
        for (int x = 0; x < 32; ++x)
          crop.values[crop.index(x, y, z)] = full.at(x0 + x, y0 + y, z0 + z);
      }
    }
    const std::string path = (std::filesystem::temp_directory_path() /
                              ("erp_mri_crop_" + std::to_string(getpid()) + ".nrrd"))
                                 .string();
    save_nrrd(crop, path, VoxelType::kUint8, false);
    SceneRequest mri;
    mri.volume_path = path;
    mri.width = mri.height = 64;
    mri.eye = Vec3{15.5, 15.5, -10};  // close: several regions
    record("Colin27 crop 32^3", mri);
    std::filesystem::remove(path);
  } else {
    std::printf("recorded frames: FAIL: %s missing (install mricron-data)\n", ch2.c_str());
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
