#pragma once

#include <array>
#include <optional>
#include <string>

#include "reference/volume.h"

namespace erp {

enum class Endian { kLittle, kBig };

// What the command line says about a headerless raw file. `dims` present means "this is raw",
// whatever the file's extension.
struct RawLayout {
  std::optional<std::array<long long, 3>> dims;
  VoxelType type = VoxelType::kUint8;
  Endian endian = Endian::kLittle;
  std::array<double, 3> spacing{1, 1, 1};
};

// Loads NRRD (.nrrd/.nhdr, through teem), NIfTI-1 (.nii/.nii.gz, through nifticlib) or raw.
// Throws InputError with a one-line message naming the file and the problem. A header that
// declares more than `max_voxels` is refused before any voxel memory is allocated.
Volume load_volume(const std::string& path, const RawLayout& raw = {},
                   std::size_t max_voxels = kMaxVoxels);

// Writers for fixtures, phantoms and round trips; values are rounded and clamped to `type`.
void save_nrrd(const Volume& volume, const std::string& path, VoxelType type, bool gzip);
void save_nifti(const Volume& volume, const std::string& path, VoxelType type);
void save_raw(const Volume& volume, const std::string& path, VoxelType type, Endian endian);

}  // namespace erp
