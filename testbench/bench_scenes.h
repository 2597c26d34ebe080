#pragma once
// The real volume the benches run besides the phantoms: a 32^3 crop of the Colin27 MRI
// (Debian's mricron-data) seen from close in front, so its frame has several regions.

#include <array>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "reference/scene.h"

namespace erp::rtl {

inline constexpr const char* kColin27Path = "/usr/share/mricron/templates/ch2.nii.gz";

// The crop's request; none, after a FAIL line naming `bench`, when the file is missing.
inline std::optional<SceneRequest> colin27_crop(const char* bench) {
  if (!std::filesystem::exists(kColin27Path)) {
    std::printf("%s: FAIL: %s missing (install mricron-data)\n", bench, kColin27Path);
    return std::nullopt;
  }
  SceneRequest mri;
  mri.volume_path = kColin27Path;
  mri.crop = std::array<int, 6>{74, 92, 74, 32, 32, 32};  // the centre of the 181x217x181 head
  mri.eye = Vec3{15.5, 15.5, -10};                        // close: several regions
  return mri;
}

}  // namespace erp::rtl
